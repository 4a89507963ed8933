#version 330 core
// A loop whose condition never fails: float x + 1 stops growing at 2^24, and no compiler can drop
// the loop without knowing that. llvmpipe (no GPU watchdog) ends every loop after 65 535
// iterations, so each point finishes, but a batch of check's points takes far longer than the
// eval deadline, which stops it (docs/check-safety.md).

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float x = sigma + 1.0;
    while (x > 0.0)
        x += 1.0;
    return rho * x;
}
