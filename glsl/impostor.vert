#version 330 core
// A ray-cast sphere impostor: one screen-aligned quad per sphere instance under the orthographic
// camera looking down -z, reaching half a pixel beyond the silhouette: every pixel whose centre
// lies within r + 1/2, the reach of the coverage, is rasterized. sphere.frag (ONLAB_IMPOSTOR)
// finds the exact normal per pixel and the pixel's analytic coverage. The quad's corners come from gl_VertexID (a 4-vertex strip);
// everything else is per instance.
// The centre from the bottom-left corner, and the radius, in pixels.
layout(location = 0) in vec3 onlab_i_center_radius_px;
layout(location = 1) in vec4 onlab_i_material;    // sigma, rho.rgb
layout(location = 2) in vec4 onlab_i_roughness_a; // on_roughness(sigma): r09, r13, r33, r57
layout(location = 3) in vec2 onlab_i_roughness_b; // fon_r, fon_a

uniform vec2 onlab_viewport_px;

flat out vec3 onlab_v_center_radius_px;
flat out vec4 onlab_v_material;
flat out vec4 onlab_v_roughness_a;
flat out vec2 onlab_v_roughness_b;

void main()
{
    vec2 corner = vec2(gl_VertexID & 1, (gl_VertexID >> 1) & 1) * 2.0 - 1.0;
    vec2 px = onlab_i_center_radius_px.xy + corner * (onlab_i_center_radius_px.z + 0.5);
    gl_Position = vec4(px / onlab_viewport_px * 2.0 - 1.0, 0.0, 1.0);
    onlab_v_center_radius_px = onlab_i_center_radius_px;
    onlab_v_material = onlab_i_material;
    onlab_v_roughness_a = onlab_i_roughness_a;
    onlab_v_roughness_b = onlab_i_roughness_b;
}
