#version 330 core
// Forward shading of one sphere by one model. Two dispatch designs:
// - ONLAB_MODEL defined (the default): the model is a compile-time constant, and so is the LUT
//   switch (ONLAB_USE_LUT 0 or 1, where the model has a LUT mode): only the code that the draw
//   runs remains. llvmpipe runs at least part of a branch's untaken side even where the
//   condition is a uniform, so a program holding both sides of the switch shades slower
//   (docs/tradeoff.md counts how much slower: the forms the shaders replaced).
// - not defined: the chapter's design of one program for every model, the model and the LUT
//   chosen by uniforms.
// Two geometries:
// - ONLAB_IMPOSTOR defined (the default renderer): a quad per sphere from impostor.vert, the
//   material per instance; the exact normal at the pixel centre, and the pixel's analytic
//   coverage at the silhouette, composited over the background here or blended as alpha (below).
//   With ONLAB_TILES too, a grid of small spheres: a rectangle of cells at a time, each pixel's
//   sphere the one of the cell that holds it, its sigma read from onlab_column_sigmas.
// - not defined: the tessellated sphere of sphere.vert, the material as uniforms, the normal
//   interpolated between the facets' vertices (multisampled for its silhouette).
// A user model (file:PATH): "onlab:brdf" is user_brdf's prototype, the user's file is compiled
// after this file's last line (so nothing in it can rewrite main), ONLAB_USER_MODEL is defined,
// main calls user_brdf, and no onlab BRDF code is in the program. So every global name here
// carries the reserved prefix onlab_ (docs/user-shaders.md), and the library's (Roughness, PI)
// appear only outside ONLAB_USER_MODEL. A user program has no difference view (the reference
// would be onlab code in it): the renderer refuses one.
#include "onlab:brdf"
#include "heat.glsl"

#ifndef ONLAB_USER_MODEL
#ifdef ONLAB_MODEL
const int onlab_model = ONLAB_MODEL;
#else
uniform int onlab_model;
#endif
#ifdef ONLAB_USE_LUT // per-model programs (and SPIR-V, which has no bool uniforms)
const bool onlab_use_lut = ONLAB_USE_LUT != 0;
#else
uniform bool onlab_use_lut;
#endif
#endif
#ifdef ONLAB_TILES
flat in vec4 onlab_v_grid; // the cells' origin (bottom-left) and side, the spheres' radius
flat in vec4 onlab_v_grid_rho_columns; // the grid's rho, its columns
// Each column's sigma. The roughness is on_roughness(sigma) here, of which the model keeps only
// what it uses: llvmpipe gathers a texel lane by lane, so every channel fetched costs more.
uniform samplerBuffer onlab_column_sigmas;
#elif defined(ONLAB_IMPOSTOR)
flat in vec3 onlab_v_center_radius_px; // from the bottom-left corner, in pixels
flat in vec4 onlab_v_material;         // sigma, rho.rgb
flat in vec4 onlab_v_roughness_a; // on_roughness(sigma), computed once per material on the CPU
flat in vec2 onlab_v_roughness_b;
#else
uniform float onlab_sigma;
#ifndef ONLAB_USER_MODEL
uniform Roughness onlab_roughness; // on_roughness(onlab_sigma), once per material on the CPU
#endif
uniform vec3 onlab_rho;
in vec3 onlab_v_normal;
#endif
// Towards the viewer: the orthographic camera's, the same at every pixel. A constant, not a
// uniform, so that the models fold it in: llvmpipe runs far fewer instructions for each
// (docs/tradeoff.md, the forms the shaders replaced).
const vec3 onlab_view_dir = vec3(0.0, 0.0, 1.0);
#ifdef ONLAB_IMPOSTOR
// The frame's uniforms, passed on by impostor.vert as flat inputs: llvmpipe reads a uniform in
// a fragment shader at a far higher cost than a flat input (docs/tradeoff.md, as above). What
// stays a uniform here: the tables, the difference view's scale, the chapter's one program's
// switches, a user's @params (tests/render/test_programs.cpp).
flat in vec3 onlab_v_light_dir; // onlab_light_dir: unit, towards the light
// onlab_irradiance (E0); onlab_background; onlab_over_background, 1 or 0: where no two spheres'
// quads overlap (the grid), a silhouette pixel is composited over the background here, and
// blending stays off (a blended float target costs every pixel a read); otherwise the coverage
// goes out as alpha, blended over what was drawn before.
flat in vec3 onlab_v_frame;
#else
uniform vec3 onlab_light_dir;   // unit, towards the light
uniform float onlab_irradiance; // E0
#endif
#ifdef ONLAB_REFERENCE_MODEL // the difference view: |model - reference| as a heat map
uniform float onlab_difference_scale; // the heat map's top, in pi Lr/(rho E0)
#endif

layout(location = 0) out vec4 onlab_o_color; // linear radiance
// The normal and sigma shaded with, for accuracy checks.
layout(location = 1) out vec4 onlab_o_inputs;

#ifdef ONLAB_IMPOSTOR
// The fraction of this pixel inside the circle: the silhouette taken as straight across the
// pixel, at the distance of the pixel centre (0 outside r + 1/2, 1 inside r - 1/2).
float onlab_coverage_at(float dist, float r) { return clamp(r - dist + 0.5, 0.0, 1.0); }

// The unit normal the pixel is shaded with: exact at the pixel centre where the pixel is fully
// covered; in a silhouette pixel, at the centroid of its covered strip, at m r = r - coverage/2 =
// (r + dist - 1/2)/2 from the centre, which is continuous with the inside and stays on the sphere
// where coverage > 0 (outside, main() writes what is behind the pixel instead).
// Every shading step waits for the normal, and llvmpipe computes both sides of the choice for
// every pixel, so each side waits for as little as it can, its slow operations side by side: the
// inside's on d alone, the silhouette's on dist (1/dist as dist times 1/dd, not after dist).
// docs/tradeoff.md (where the shading time goes) times this against the form it replaced.
vec3 onlab_impostor_normal(vec2 d, float dist, float r, float coverage)
{
    float inv_r = 1.0 / r; // the instance's: on no pixel's path
    float dd = dot(d, d);
    // dd's floor: 0 * 1e30, not inf * 0 = NaN, where the pixel centre is the sphere's. That pixel
    // takes the inside's normal, except in a sphere under half a pixel, which covers no pixel
    // whole: there it gets (0, 0, z_rim), finite. (Choosing the inside at dd = 0 instead, a
    // second term in `full`, made every model's shading slower on llvmpipe; the floor did not.)
    float inv_dist = dist * (1.0 / max(dd, 1e-30));
    float scale_rim = 0.5 * inv_r + (0.5 * (r - 0.5) * inv_r) * inv_dist; // m / dist
    float m = 0.5 * inv_r * (r + dist - 0.5);
    bool full = coverage >= 1.0;
    vec2 xy = d * (full ? inv_r : scale_rim);
    float z_full = sqrt(max(0.0, 1.0 - dd * (inv_r * inv_r)));
    float z_rim = sqrt(max(0.0, 1.0 - m * m));
    return vec3(xy, full ? z_full : z_rim);
}
#endif

void main()
{
#ifdef ONLAB_IMPOSTOR
    vec3 light = onlab_v_light_dir;
    float irradiance = onlab_v_frame.x;
    float background = onlab_v_frame.y;
    bool over_background = onlab_v_frame.z != 0.0;
#else
    vec3 light = onlab_light_dir;
    float irradiance = onlab_irradiance;
#endif
#ifdef ONLAB_TILES
    // The cell that holds the pixel centre, its sphere centred in it. At the grid's edge float
    // rounding may give the cell beyond, where the pixel is outside every circle; its column is
    // clamped to the table, which GL leaves undefined beyond its end.
    vec2 cell = floor((gl_FragCoord.xy - onlab_v_grid.xy) * (1.0 / onlab_v_grid.z));
    vec3 center_radius_px = vec3(onlab_v_grid.xy + (cell + 0.5) * onlab_v_grid.z, onlab_v_grid.w);
    int column = int(clamp(cell.x, 0.0, onlab_v_grid_rho_columns.w - 1.0));
    vec4 material =
        vec4(texelFetch(onlab_column_sigmas, column).x, onlab_v_grid_rho_columns.rgb);
#elif defined(ONLAB_IMPOSTOR)
    vec3 center_radius_px = onlab_v_center_radius_px;
    vec4 material = onlab_v_material;
    vec4 roughness_a = onlab_v_roughness_a;
    vec2 roughness_b = onlab_v_roughness_b;
#endif
#ifdef ONLAB_IMPOSTOR
    vec2 d = gl_FragCoord.xy - center_radius_px.xy;
    float dist = length(d);
    // No discard outside the circle: llvmpipe runs more instructions a frame with one than without
    // (counted as docs/tradeoff.md's "Instructions a frame" are). Such a pixel writes what is
    // behind it instead (below).
    float coverage = onlab_coverage_at(dist, center_radius_px.z);
    vec3 n = onlab_impostor_normal(d, dist, center_radius_px.z, coverage);
    float sigma = material.x;
    vec3 rho = material.yzw;
#if defined(ONLAB_TILES) && !defined(ONLAB_USER_MODEL)
    Roughness rough = on_roughness(sigma);
#elif !defined(ONLAB_USER_MODEL)
    Roughness rough = Roughness(roughness_a.x, roughness_a.y, roughness_a.z, roughness_a.w,
                                roughness_b.x, roughness_b.y);
#endif
#else
    vec3 n = normalize(onlab_v_normal);
    float sigma = onlab_sigma;
    vec3 rho = onlab_rho;
#ifndef ONLAB_USER_MODEL
    Roughness rough = onlab_roughness;
#endif
    const float coverage = 1.0; // the multisampling's
#endif
#ifdef ONLAB_USER_MODEL
    // Clamped at 0 for display, as onlab_brdf() clamps the built-ins (a NaN stays a NaN);
    // eval.frag keeps a user's negative values for check.
    vec3 f = user_brdf(n, light, onlab_view_dir, sigma, rho);
    f = mix(f, vec3(0.0), lessThan(f, vec3(0.0)));
#else
    vec3 f = onlab_brdf(onlab_model, onlab_use_lut, n, light, onlab_view_dir, sigma,
                        rough, rho);
#endif
#ifdef ONLAB_REFERENCE_MODEL
    vec3 r = onlab_brdf(ONLAB_REFERENCE_MODEL, false, n, light, onlab_view_dir, sigma,
                        rough, rho);
    // The green channel (luminance's largest share), in the units of app/brdf/error_units.h's
    // error_units: pi Lr/(rho E0), or pi Lr/E0 below rho = 1e-3.
    float e = abs(f.g - r.g) * PI / (rho.g >= 1e-3 ? rho.g : 1.0);
    vec3 color = onlab_heat(e / onlab_difference_scale);
#else
    vec3 color = f * irradiance;
#endif
#ifdef ONLAB_IMPOSTOR
    // Outside the circle the pixel keeps what is behind it: the background where no quads
    // overlap (the value the clear wrote), else alpha 0 under blending; selected, not blended,
    // so that a NaN shaded there cannot reach it.
    if (coverage <= 0.0)
        onlab_o_color = over_background ? vec4(vec3(background), 1.0) : vec4(0.0);
    else if (over_background)
        onlab_o_color =
            vec4(coverage < 1.0 ? mix(vec3(background), color, coverage) : color, 1.0);
    else
        onlab_o_color = vec4(color, coverage);
#else
    onlab_o_color = vec4(color, 1.0);
#endif
    // A silhouette pixel's colour is a blend with the background: no one shading to check.
    onlab_o_inputs = coverage >= 1.0 ? vec4(n, sigma) : vec4(0.0);
}
