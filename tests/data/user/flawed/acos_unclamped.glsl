#version 330 core
// Flawed on purpose (onlab check's gallery): Oren & Nayar 1994's full model (eq. 30, L1, and
// eq. 39, L2) with theta from acos of the raw dot products. A normalised interpolated normal is
// often a few ULP longer than 1, N.L then exceeds 1, and acos of it is NaN.
const float PI = 3.14159265358979323846;

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float nl = dot(n, l), nv = dot(n, v);
    if (nl <= 0.0)
        return vec3(0.0);
    float theta_i = acos(nl), theta_r = acos(nv); // the flaw: acos(clamp(x, -1.0, 1.0)) meant
    float alpha = max(theta_i, theta_r), beta = min(theta_i, theta_r);
    vec3 lp = l - n * nl, vp = v - n * nv;
    float lv = dot(lp, lp) * dot(vp, vp);
    float cos_phi = lv > 1e-30 ? dot(lp, vp) / sqrt(lv) : 0.0;
    float s2 = min(sigma * sigma, 1e30);
    float r09 = s2 / (s2 + 0.09);
    float c1 = 1.0 - 0.5 * s2 / (s2 + 0.33);
    float tb = 2.0 * beta / PI;
    float c2 = 0.45 * r09 * (cos_phi >= 0.0 ? sin(alpha) : sin(alpha) - tb * tb * tb);
    float ab = 4.0 * alpha * beta / (PI * PI);
    float c3 = 0.125 * r09 * ab * ab;
    vec3 l1 = rho / PI * nl *
              (c1 + cos_phi * c2 * tan(beta) + (1.0 - abs(cos_phi)) * c3 * tan(0.5 * (alpha + beta)));
    vec3 l2 = 0.17 * rho * rho / PI * nl * s2 / (s2 + 0.13) * (1.0 - cos_phi * tb * tb);
    return max(l1 + l2, vec3(0.0)); // L1 < 0 at grazing back-scatter: the sum is clamped
}
