#version 330 core
// onlab's eon as a user shader: the built-in's own GLSL (copied into lib/), clamped at 0 as
// onlab's dispatch clamps it. Loaded as file:tests/data/user/eon.glsl it must match eon.
#include "lib/oren_nayar.glsl"
#include "lib/eon.glsl"

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    vec3 f = eon(n, l, v, on_roughness(sigma), rho, true);
    return mix(f, vec3(0.0), lessThan(f, vec3(0.0))); // as onlab_brdf(): a NaN stays a NaN
}
