#version 330 core
// Flawed on purpose (onlab check's gallery): eq. 47 with the footnote's 0.57 in A where the
// text's 0.33 is meant. onlab keeps that variant as a model of its own, on-simple-057: check
// names it, and the verdict against on-simple fails.
const float PI = 3.14159265358979323846;

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float nl = dot(n, l), nv = dot(n, v);
    if (nl <= 0.0)
        return vec3(0.0);
    float s2 = min(sigma * sigma, 1e30);
    float A = 1.0 - 0.5 * s2 / (s2 + 0.57); // the flaw: 0.33 meant
    float B = 0.45 * s2 / (s2 + 0.09);
    float s = dot(l, v) - nl * nv;
    float cos_beta = max(min(nl, 1.0), clamp(nv, 0.0, 1.0));
    return rho / PI * min(nl, 1.0) * (A + B * max(s, 0.0) / cos_beta);
}
