#version 330 core
// A ray-cast sphere impostor: one screen-aligned square per sphere instance under the orthographic
// camera looking down -z, reaching half a pixel beyond the silhouette: every pixel whose centre
// lies within r + 1/2, the reach of the coverage, is rasterized. sphere.frag (ONLAB_IMPOSTOR)
// finds the exact normal per pixel and the pixel's analytic coverage. The square is a point of
// that size (onlab_points: one vertex, and one primitive to set up instead of two triangles that
// each shade the blocks along their shared diagonal), or a quad whose corners come from
// gl_VertexID (a 4-vertex strip) where a sphere is wider than the GL's largest point. Everything
// else is per instance, or the frame's.
// ONLAB_TILES, for a grid of small spheres: no instances, but one triangle over the whole
// viewport, which the renderer's scissor cuts to a rectangle of one program's cells; sphere.frag
// finds each pixel's cell and its sphere, the column's sigma read from onlab_column_sigmas. A
// point per sphere costs llvmpipe its setup, and the 4x4 blocks that its edges cut, each sphere
// over again.
#ifdef ONLAB_TILES
uniform vec4 onlab_grid; // GridCells: origin_px (its bottom-left corner), cell_px, radius_px
uniform vec4 onlab_grid_rho_columns; // the grid's rho, and its columns
flat out vec4 onlab_v_grid;
flat out vec4 onlab_v_grid_rho_columns;
#else
// The centre from the bottom-left corner, and the radius, in pixels.
layout(location = 0) in vec3 onlab_i_center_radius_px;
layout(location = 1) in vec4 onlab_i_material;    // sigma, rho.rgb
layout(location = 2) in vec4 onlab_i_roughness_a; // on_roughness(sigma): r09, r13, r33, r57
layout(location = 3) in vec2 onlab_i_roughness_b; // fon_r, fon_a
uniform vec2 onlab_viewport_px;
uniform bool onlab_points;
flat out vec3 onlab_v_center_radius_px;
flat out vec4 onlab_v_material;
flat out vec4 onlab_v_roughness_a;
flat out vec2 onlab_v_roughness_b;
#endif

// The frame's, passed on flat (sphere.frag says why).
uniform vec3 onlab_light_dir;   // unit, towards the light
uniform float onlab_irradiance; // E0
uniform float onlab_background;
uniform bool onlab_over_background;
flat out vec3 onlab_v_light_dir;
flat out vec3 onlab_v_frame; // irradiance, background, over_background (1 or 0)

void main()
{
#ifdef ONLAB_TILES
    gl_Position = vec4(vec2(gl_VertexID & 1, gl_VertexID >> 1) * 4.0 - 1.0, 0.0, 1.0);
    onlab_v_grid = onlab_grid;
    onlab_v_grid_rho_columns = onlab_grid_rho_columns;
#else
    float reach = onlab_i_center_radius_px.z + 0.5;
    gl_PointSize = 2.0 * reach; // ignored for the quad
    vec2 corner = onlab_points ? vec2(0.0)
                               : vec2(gl_VertexID & 1, (gl_VertexID >> 1) & 1) * 2.0 - 1.0;
    vec2 px = onlab_i_center_radius_px.xy + corner * reach;
    gl_Position = vec4(px / onlab_viewport_px * 2.0 - 1.0, 0.0, 1.0);
    onlab_v_center_radius_px = onlab_i_center_radius_px;
    onlab_v_material = onlab_i_material;
    onlab_v_roughness_a = onlab_i_roughness_a;
    onlab_v_roughness_b = onlab_i_roughness_b;
#endif
    onlab_v_light_dir = onlab_light_dir;
    onlab_v_frame = vec3(onlab_irradiance, onlab_background, onlab_over_background ? 1.0 : 0.0);
}
