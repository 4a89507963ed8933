// One entry point for every model: the model and the LUT switch are uniforms in the chapter's
// design of one program, constants in each model's own (sphere.frag). Clamps every model at 0.
#include "oren_nayar.glsl"
#include "chapter.glsl"
#include "eon.glsl"

// Shared with app/brdf/models.h (enum class ModelId).
const int MODEL_LAMBERT = 0;
const int MODEL_ON_FULL = 1;
const int MODEL_ON_FULL_L1 = 2;
const int MODEL_ON_SIMPLE = 3;
const int MODEL_ON_SIMPLE_057 = 4;
const int MODEL_CHAPTER_FULL = 5;
const int MODEL_CHAPTER_SIMPLE = 6;
const int MODEL_UNLIT = 7; // a constant colour: the cost floor of the benchmark
const int MODEL_FUJII = 8;
const int MODEL_EON = 9;
const int MODEL_EON_APPROX = 10;

uniform sampler2D u_sin_tan_lut; // onlab's table; bound only when a +lut model is drawn
uniform sampler2D u_chapter_lut; // the chapter's table; likewise
uniform sampler2D u_full_lut;    // the full model's RGBA table (on-full+lut); likewise

// The full model with or without its table: the same LUT switch as the simplified models'.
vec3 on_full_switch(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho, bool use_lut, bool with_l2)
{
    vec3 l1, l2;
    if (use_lut)
        on_full_lut_terms(n, l, v, r, rho, u_full_lut, l1, l2);
    else
        on_full_terms(n, l, v, r, rho, l1, l2);
    return with_l2 ? l1 + l2 : l1;
}

// r: the material's on_roughness(sigma), computed once per material where it can be (the sphere
// shader's uniform); the chapter's literal ports take sigma itself.
vec3 onlab_brdf(int model, bool use_lut, vec3 n, vec3 l, vec3 v, float sigma, Roughness r, vec3 rho)
{
    vec3 f;
    switch (model) {
    case MODEL_LAMBERT: f = lambert(n, l, rho); break;
    case MODEL_ON_FULL: f = on_full_switch(n, l, v, r, rho, use_lut, true); break;
    case MODEL_ON_FULL_L1: f = on_full_switch(n, l, v, r, rho, use_lut, false); break;
    case MODEL_ON_SIMPLE:
        f = use_lut ? on_simple_lut(n, l, v, r, rho, false, u_sin_tan_lut)
                    : on_simple(n, l, v, r, rho, false);
        break;
    case MODEL_ON_SIMPLE_057:
        f = use_lut ? on_simple_lut(n, l, v, r, rho, true, u_sin_tan_lut)
                    : on_simple(n, l, v, r, rho, true);
        break;
    case MODEL_CHAPTER_FULL: f = chapter_full(n, l, v, sigma, rho); break;
    case MODEL_CHAPTER_SIMPLE:
        f = chapter_simple_switch(n, l, v, sigma, rho, use_lut, u_chapter_lut);
        break;
    case MODEL_UNLIT: f = rho * (1.0 / PI); break;
    case MODEL_FUJII: f = fujii(n, l, v, r, rho); break;
    case MODEL_EON: f = eon(n, l, v, r, rho, true); break;
    case MODEL_EON_APPROX: f = eon(n, l, v, r, rho, false); break;
    default: f = vec3(1.0, 0.0, 1.0); // an unknown id shows as magenta, never silently
    }
    // Clamp the sum, not the terms: L1 goes negative at grazing back-scatter for sigma > 0.66.
    // Not max(f, 0), which may turn a NaN into 0 and so hide where the chapter's code breaks.
    return mix(f, vec3(0.0), lessThan(f, vec3(0.0)));
}

// The same with the constants computed here, per fragment (eval, where sigma varies per row).
vec3 onlab_brdf(int model, bool use_lut, vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    return onlab_brdf(model, use_lut, n, l, v, sigma, on_roughness(sigma), rho);
}
