#version 330 core
// A stranger's shader that tries to paste a secret into its source, for the compile error to
// quote it: refused in one line before any GL work (docs/check-safety.md).
#include "../../../../.ssh/id_rsa"

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    return rho * max(dot(n, l), 0.0) / 3.14159265;
}
