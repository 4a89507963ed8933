#version 330 core
// Flawed on purpose (onlab check's gallery): eq. 47 without the max(0, cos phi). Back-scatter
// (cos phi < 0) then subtracts: at sigma = pi/2, theta_i = theta_r = 60 deg, phi = 180 deg,
// A = 0.56 and B sin(alpha) tan(beta) = 0.65, so the value goes negative.
const float PI = 3.14159265358979323846;

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float nl = dot(n, l), nv = dot(n, v);
    if (nl <= 0.0)
        return vec3(0.0);
    float s2 = min(sigma * sigma, 1e30);
    float A = 1.0 - 0.5 * s2 / (s2 + 0.33);
    float B = 0.45 * s2 / (s2 + 0.09);
    float s = dot(l, v) - nl * nv; // sin(theta_i) sin(theta_r) cos(phi)
    float cos_beta = max(min(nl, 1.0), clamp(nv, 0.0, 1.0));
    return rho / PI * min(nl, 1.0) * (A + B * s / cos_beta); // the flaw: s, not max(s, 0)
}
