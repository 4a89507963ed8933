#version 330 core
// A ray-cast sphere impostor: one screen-aligned quad per sphere instance under the orthographic
// camera looking down -z, reaching half a pixel beyond the silhouette: every pixel whose centre
// lies within r + 1/2, the reach of the coverage, is rasterized. sphere.frag (ONLAB_IMPOSTOR)
// finds the exact normal per pixel and the pixel's analytic coverage. The quad's corners come from gl_VertexID (a 4-vertex strip);
// everything else is per instance.
layout(location = 0) in vec3 i_center_radius_px; // centre from the bottom-left corner, radius
layout(location = 1) in vec4 i_material;         // sigma, rho.rgb
layout(location = 2) in vec4 i_roughness_a;      // on_roughness(sigma): r09, r13, r33, r57
layout(location = 3) in vec2 i_roughness_b;      // fon_r, fon_a

uniform vec2 u_viewport_px;

flat out vec3 v_center_radius_px;
flat out vec4 v_material;
flat out vec4 v_roughness_a;
flat out vec2 v_roughness_b;

void main()
{
    vec2 corner = vec2(gl_VertexID & 1, (gl_VertexID >> 1) & 1) * 2.0 - 1.0;
    vec2 px = i_center_radius_px.xy + corner * (i_center_radius_px.z + 0.5);
    gl_Position = vec4(px / u_viewport_px * 2.0 - 1.0, 0.0, 1.0);
    v_center_radius_px = i_center_radius_px;
    v_material = i_material;
    v_roughness_a = i_roughness_a;
    v_roughness_b = i_roughness_b;
}
