#version 330 core
// Flawed on purpose (onlab check's gallery): the full model (eq. 30 and 39) with tan(beta) taken
// as is. Where both directions graze, beta -> pi/2 and tan(beta) -> inf while cos(theta_i) -> 0:
// the product is at most 1 in exact arithmetic, but beta rounded to float near pi/2 carries a
// relative error in pi/2 - beta of ~30% at pi/2 - beta = 1e-7 (float spacing there is 1.2e-7),
// and tan(beta) with it. onlab folds cos(theta_i) into the tangent instead.
const float PI = 3.14159265358979323846;

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float nl = dot(n, l), nv = dot(n, v);
    if (nl <= 0.0)
        return vec3(0.0);
    float cos_i = min(nl, 1.0), cos_r = clamp(nv, 0.0, 1.0);
    float theta_i = acos(cos_i), theta_r = acos(cos_r);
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
    float tan_beta = tan(beta); // the flaw: unbounded as beta -> pi/2
    vec3 l1 = rho / PI * cos_i *
              (c1 + cos_phi * c2 * tan_beta + (1.0 - abs(cos_phi)) * c3 * tan(0.5 * (alpha + beta)));
    vec3 l2 = 0.17 * rho * rho / PI * cos_i * s2 / (s2 + 0.13) * (1.0 - cos_phi * tb * tb);
    return max(l1 + l2, vec3(0.0));
}
