#version 330 core
// Flawed on purpose (onlab check's gallery): eq. 47 of Oren & Nayar 1994, but fed sigma^2 where
// the slope sigma is meant (an engine's "roughness" squared once too often). The model then
// behaves as at sigma' = sigma^2: check's mapping law finds p = 2.
const float PI = 3.14159265358979323846;

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float nl = dot(n, l), nv = dot(n, v);
    if (nl <= 0.0)
        return vec3(0.0);
    float roughness = sigma * sigma;             // the flaw: meant roughness = sigma
    float s2 = min(roughness * roughness, 1e30); // overflows float past 1.8e19
    float A = 1.0 - 0.5 * s2 / (s2 + 0.33);
    float B = 0.45 * s2 / (s2 + 0.09);
    float s = dot(l, v) - nl * nv;
    float cos_beta = max(min(nl, 1.0), clamp(nv, 0.0, 1.0));
    return rho / PI * min(nl, 1.0) * (A + B * max(s, 0.0) / cos_beta);
}
