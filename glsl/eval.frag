#version 330 core
// onlab eval --backend gl: one fragment per input row, the real onlab_brdf() on it, written to
// an RGBA32F framebuffer. n = +z; l and v come from the CPU as float vectors.
#include "brdf/dispatch.glsl"

uniform sampler2D u_light_sigma; // xyz = l, w = sigma
uniform sampler2D u_view_rho;    // xyz = v, w = rho
uniform int u_model;
uniform bool u_use_lut;

out vec4 o_value;

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 a = texelFetch(u_light_sigma, p, 0);
    vec4 b = texelFetch(u_view_rho, p, 0);
    vec3 f = onlab_brdf(u_model, u_use_lut, vec3(0.0, 0.0, 1.0), a.xyz, b.xyz, a.w, vec3(b.w));
    o_value = vec4(f, 1.0);
}
