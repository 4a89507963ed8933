#version 330 core
// Flawed on purpose (onlab check's gallery): eq. 47 with cos(phi_r - phi_i) taken as dot(l, v),
// the cosine between the directions themselves, not between their projections on the surface.
// It adds cos(theta_i) cos(theta_r) to cos(phi): at theta_i = theta_r = 45 deg, phi = 90 deg the
// term is B cos(45)^2 sin(45) tan(45) cos(45) = B / 4 (0.11 at sigma = pi/2) where it is 0.
const float PI = 3.14159265358979323846;

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float cos_i = clamp(dot(n, l), 0.0, 1.0), cos_r = clamp(dot(n, v), 0.0, 1.0);
    if (dot(n, l) <= 0.0)
        return vec3(0.0);
    float theta_i = acos(cos_i), theta_r = acos(cos_r);
    float alpha = max(theta_i, theta_r), beta = min(theta_i, theta_r);
    float s2 = min(sigma * sigma, 1e30);
    float A = 1.0 - 0.5 * s2 / (s2 + 0.33);
    float B = 0.45 * s2 / (s2 + 0.09);
    float cos_phi = dot(l, v); // the flaw: not projected onto the surface
    return rho / PI * cos_i * (A + B * max(0.0, cos_phi) * sin(alpha) * tan(beta));
}
