#version 330 core
// Forward shading of one sphere by one model. Two dispatch designs:
// - ONLAB_MODEL defined (the default): the model is a compile-time constant, so only its code
//   remains; the LUT switch stays a uniform, as in the chapter's shader.
// - not defined: the chapter's design of one program for every model, the model and the LUT
//   chosen by uniforms.
// ONLAB_USE_LUT 0 or 1 makes the LUT switch a constant as well (SPIR-V has no bool uniforms).
#include "brdf/dispatch.glsl"
#include "heat.glsl"

#ifdef ONLAB_MODEL
const int c_model = ONLAB_MODEL;
#else
uniform int u_model;
#endif
#ifdef ONLAB_USE_LUT // the LUT switch as a constant too: for instruction counts (see bench)
const bool u_use_lut = ONLAB_USE_LUT != 0;
#else
uniform bool u_use_lut;
#endif
uniform float u_sigma;
uniform Roughness u_roughness; // on_roughness(u_sigma), computed once per material on the CPU
uniform vec3 u_rho;
uniform vec3 u_light_dir;   // unit, towards the light
uniform vec3 u_view_dir;    // unit, towards the viewer
uniform float u_irradiance; // E0
#ifdef ONLAB_REFERENCE_MODEL // the difference view: |model - reference| as a heat map
uniform float u_difference_scale; // the heat map's top, in pi Lr/(rho E0)
#endif

in vec3 v_normal;
layout(location = 0) out vec4 o_color;  // linear radiance
layout(location = 1) out vec4 o_inputs; // the normal and sigma shaded with, for accuracy checks

void main()
{
    vec3 n = normalize(v_normal);
#ifdef ONLAB_MODEL
    vec3 f = onlab_brdf(c_model, u_use_lut, n, u_light_dir, u_view_dir, u_sigma, u_roughness, u_rho);
#else
    vec3 f = onlab_brdf(u_model, u_use_lut, n, u_light_dir, u_view_dir, u_sigma, u_roughness, u_rho);
#endif
#ifdef ONLAB_REFERENCE_MODEL
    vec3 r = onlab_brdf(ONLAB_REFERENCE_MODEL, false, n, u_light_dir, u_view_dir, u_sigma,
                        u_roughness, u_rho);
    // The green channel (luminance's largest share), in the units of app/brdf/extremes.h's
    // error_units: pi Lr/(rho E0), or pi Lr/E0 below rho = 1e-3.
    float e = abs(f.g - r.g) * PI / (u_rho.g >= 1e-3 ? u_rho.g : 1.0);
    o_color = vec4(heat(e / u_difference_scale), 1.0);
#else
    o_color = vec4(f * u_irradiance, 1.0);
#endif
    o_inputs = vec4(n, u_sigma);
}
