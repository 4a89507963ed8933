#version 330 core
// Flawed on purpose (onlab check's gallery): the full model's L1 (eq. 30) as the chapter writes
// it, with its gamma = dot(v - n (v.n), l - n (l.n)) used as cos(phi) unnormalised: that is
// sin(theta_i) sin(theta_r) cos(phi), too small by the two sines. Everything else as the paper
// says (acos clamped, pi exact). onlab ports the chapter as chapter-full (gamma unnormalised, and
// pi as 3.14159): check names it.
const float PI = 3.14159265358979323846;

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float nl = dot(n, l), nv = dot(n, v);
    if (nl <= 0.0)
        return vec3(0.0);
    float cos_i = min(nl, 1.0), cos_r = clamp(nv, 0.0, 1.0);
    float theta_i = acos(cos_i), theta_r = acos(cos_r);
    float alpha = max(theta_i, theta_r), beta = min(theta_i, theta_r);
    float gamma = dot(v - n * nv, l - n * nl); // the flaw: not divided by the projections' lengths
    float s2 = min(sigma * sigma, 1e30);
    float r09 = s2 / (s2 + 0.09);
    float c1 = 1.0 - 0.5 * s2 / (s2 + 0.33);
    float tb = 2.0 * beta / PI;
    float c2 = 0.45 * r09 * (gamma >= 0.0 ? sin(alpha) : sin(alpha) - tb * tb * tb);
    float ab = 4.0 * alpha * beta / (PI * PI);
    float c3 = 0.125 * r09 * ab * ab;
    return max(rho / PI * cos_i *
                   (c1 + gamma * c2 * tan(beta) + (1.0 - abs(gamma)) * c3 * tan(0.5 * (alpha + beta))),
               vec3(0.0));
}
