#version 330 core
// onlab eval --backend gl: one fragment per input row, the real model on it, written to an
// RGBA32F framebuffer. n = +z; l and v come from the CPU as float vectors. "onlab:brdf" is onlab's
// library (onlab_brdf, every model behind a uniform switch) or, with ONLAB_USER_MODEL, user_brdf's
// prototype: the user's file is compiled after this one's last line (ShaderLibrary::load), so
// nothing in it can rewrite main. Every global name here carries the reserved prefix onlab_
// (docs/user-shaders.md).
#include "onlab:brdf"

uniform sampler2D onlab_light_sigma; // xyz = l, w = sigma
uniform sampler2D onlab_view_rho;    // xyz = v, w = rho
#ifndef ONLAB_USER_MODEL
uniform int onlab_model;
uniform bool onlab_use_lut;
#endif

// At location 0 by name: a second output of the user's at location 0 (written by user_brdf) is a
// link error, not a value read back in place of main's. main writes alpha = 1: the evaluator
// reads a pixel with any other alpha (a user_brdf that discards) as no value.
layout(location = 0) out vec4 onlab_value;

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 a = texelFetch(onlab_light_sigma, p, 0);
    vec4 b = texelFetch(onlab_view_rho, p, 0);
#ifdef ONLAB_USER_MODEL
    // Unclamped: check must see a user's NaN, Inf and negative values as they are.
    vec3 f = user_brdf(vec3(0.0, 0.0, 1.0), a.xyz, b.xyz, a.w, vec3(b.w));
#else
    vec3 f = onlab_brdf(onlab_model, onlab_use_lut, vec3(0.0, 0.0, 1.0), a.xyz, b.xyz, a.w,
                        vec3(b.w));
#endif
    onlab_value = vec4(f, 1.0);
}
