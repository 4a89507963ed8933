#version 330 core
// onlab's lambert as a user shader: the built-in's own GLSL (copied into lib/), clamped at 0 as
// onlab's dispatch clamps it. Loaded as file:tests/data/user/lambert.glsl it must match lambert.
#include "lib/oren_nayar.glsl"

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    vec3 f = lambert(n, l, rho);
    return mix(f, vec3(0.0), lessThan(f, vec3(0.0))); // as onlab_brdf(): a NaN stays a NaN
}
