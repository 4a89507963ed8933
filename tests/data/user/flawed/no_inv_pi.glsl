#version 330 core
// Flawed on purpose (onlab check's gallery): Oren-Nayar's qualitative model (1994, eq. 47) with
// the BRDF's 1/pi left out, the "albedo * N.L" habit of engines that fold pi into the light.
// Every value is pi times the model's: check finds scale 1/pi against on-simple.
vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float nl = dot(n, l), nv = dot(n, v);
    if (nl <= 0.0)
        return vec3(0.0);
    float s2 = min(sigma * sigma, 1e30); // sigma^2 overflows float past 1.8e19
    float A = 1.0 - 0.5 * s2 / (s2 + 0.33);
    float B = 0.45 * s2 / (s2 + 0.09);
    float s = dot(l, v) - nl * nv; // sin(theta_i) sin(theta_r) cos(phi)
    float cos_beta = max(min(nl, 1.0), clamp(nv, 0.0, 1.0));
    return rho * min(nl, 1.0) * (A + B * max(s, 0.0) / cos_beta); // the flaw: no / PI
}
