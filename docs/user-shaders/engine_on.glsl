#version 330 core
// An engine's Oren-Nayar as a user shader: its own function, which takes the roughness as the
// variance s2 = sigma^2 of the facet slopes, wrapped in the user_brdf() onlab calls.
uniform float scale; // @param(0, 2, 1) an overall factor, to try a missing or extra 1/pi

const float PI = 3.14159265358979;

// The engine's code, unchanged: f_r / rho of the simplified model (Oren & Nayar 1994, eq. 47,
// without trigonometry: max(0, cos phi) sin(alpha) tan(beta) = max(0, s) / max(cos_i, cos_r)).
float engine_oren_nayar(float NdotL, float NdotV, float LdotV, float s2)
{
    float A = 1.0 - 0.5 * s2 / (s2 + 0.33);
    float B = 0.45 * s2 / (s2 + 0.09);
    float s = LdotV - NdotL * NdotV;
    return (A + B * max(s, 0.0) / max(NdotL, NdotV)) / PI;
}

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float NdotL = dot(n, l);
    if (NdotL <= 0.0)
        return vec3(0.0); // the light below the horizon
    float NdotV = max(dot(n, v), 0.0);
    // onlab passes sigma in radians; this engine wants the variance.
    float f = engine_oren_nayar(NdotL, NdotV, dot(l, v), sigma * sigma);
    return scale * rho * f * NdotL; // Lr/E0 = f_r cos(theta_i), in 1/sr
}
