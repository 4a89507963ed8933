#version 330 core
// Oren-Nayar's qualitative model (1994, eq. 47) as a textbook writes it: A and B straight from
// sigma^2, no clamp of sigma^2. Right over onlab's own domain (sigma in [0, 1e6], what render,
// eval and scene files accept): within float rounding of on-simple there. Past sigma ~ 1.8e19,
// sigma^2 overflows float to inf and A = 1 - 0.5 inf / inf is NaN, so the "sigma extremes"
// region's probes at sigma = 1e20 (beyond the domain) are NaN wherever the light is above the
// horizon. onlab check --against on-simple passes; with --beyond-domain it fails there.
const float kInvPi = 0.3183098861837907;

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float nl = dot(n, l), nv = dot(n, v);
    if (nl <= 0.0)
        return vec3(0.0);
    float s2 = sigma * sigma; // no min(., 1e30): the textbook's form
    float A = 1.0 - 0.5 * s2 / (s2 + 0.33);
    float B = 0.45 * s2 / (s2 + 0.09);
    // max(0, cos phi) sin(alpha) tan(beta) without trigonometry: sin(theta_i) sin(theta_r)
    // cos(phi) = L.V - (N.L)(N.V), over cos(beta) = the larger cosine.
    float s = dot(l, v) - nl * nv;
    float cos_beta = max(min(nl, 1.0), clamp(nv, 0.0, 1.0));
    return rho * kInvPi * min(nl, 1.0) * (A + B * max(s, 0.0) / cos_beta);
}
