#version 330 core
// Forward shading of one sphere by one model, chosen by uniforms (model id and the LUT switch).
#include "brdf/dispatch.glsl"

uniform int u_model;
uniform bool u_use_lut;
uniform float u_sigma;
uniform vec3 u_rho;
uniform vec3 u_light_dir;  // unit, towards the light
uniform vec3 u_view_dir;   // unit, towards the viewer
uniform float u_irradiance; // E0

in vec3 v_normal;
out vec4 o_color; // linear radiance

void main()
{
    vec3 n = normalize(v_normal);
    vec3 f = onlab_brdf(u_model, u_use_lut, n, u_light_dir, u_view_dir, u_sigma, u_rho);
    o_color = vec4(f * u_irradiance, 1.0);
}
