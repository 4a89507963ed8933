#version 330 core
// A shader that never finishes (llvmpipe has no GPU watchdog): float x + 1 stops growing at 2^24,
// so the condition never fails, and no compiler can drop the loop without knowing that. Stopped
// by the eval or the whole-check deadline (docs/check-safety.md).

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float x = sigma + 1.0;
    while (x > 0.0)
        x += 1.0;
    return rho * x;
}
