// Fujii's improved Oren-Nayar model and the energy-preserving Oren-Nayar model, function for
// function with app/brdf/eon.h (which gives the sources and the derivations). Lr/E0 =
// f_r * cos(theta_i) in 1/sr, unclamped. Needs oren_nayar.glsl (Roughness, Geometry).

// 2/3 - 28/(15 pi): the average albedo of FON is A (1 + c2 r).
const float FON_C2 = 2.0 / 3.0 - 28.0 / (15.0 * PI);

// cos(theta_i) * s/t, t = max(cos_i, cos_r) if s > 0 else 1, without dividing by a vanishing t.
float fon_cos_s_over_t(Geometry g)
{
    return g.s > 0.0 ? g.s * (g.cos_i / max(g.cos_i, g.cos_r)) : g.s * g.cos_i;
}

// Fujii 2013 (FON): f_r = rho/pi * A (1 + r s/t), of a lit point.
vec3 fon_single(Geometry g, Roughness r, vec3 rho)
{
    return rho * ((1.0 / PI) * r.fon_a * (g.cos_i + r.fon_r * fon_cos_s_over_t(g)));
}

vec3 fujii(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho)
{
    Geometry g = on_geometry(n, l, v);
    if (!(g.cos_i > 0.0))
        return vec3(0.0);
    return fon_single(g, r, rho);
}

// FON's albedo deficit D(mu) = c1 - G(mu)/pi, E(mu) = 1 - A r D(mu); mu clamped to [0, 1].
float fon_albedo_deficit_exact(float mu)
{
    mu = clamp(mu, 0.0, 1.0);
    float si = safe_sqrt((1.0 - mu) * (1.0 + mu));
    // (si / mu) (1 - si^3) = si mu (1 + si + si^2) / (1 + si): no inf * 0 at mu = 0.
    float g = si * (on_angle(si, mu) - si * mu) +
              2.0 / 3.0 * (si * mu * (1.0 + si + si * si) / (1.0 + si) - si);
    return FON_C1 - (1.0 / PI) * g;
}

// The published polynomial fit of G/pi in 1 - mu.
float fon_albedo_deficit_approx(float mu)
{
    float m = 1.0 - clamp(mu, 0.0, 1.0);
    float g_over_pi =
        m * (0.0571085289 + m * (0.491881867 + m * (-0.332181442 + m * 0.0714429953)));
    return FON_C1 - g_over_pi;
}

// Never below 0: the fit overshoots c1 by 4.6e-4 at mu = 0.
float fon_albedo_deficit(float mu, bool exact)
{
    return max(exact ? fon_albedo_deficit_exact(mu) : fon_albedo_deficit_approx(mu), 0.0);
}

// Portsmouth, Kutz and Hill 2025 (EON): FON plus the multiple-scattering lobe, in deficits.
vec3 eon(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho, bool exact)
{
    Geometry g = on_geometry(n, l, v);
    if (!(g.cos_i > 0.0))
        return vec3(0.0);
    float ar = r.fon_a * r.fon_r;
    float d_i = fon_albedo_deficit(g.cos_i, exact);
    float d_o = fon_albedo_deficit(g.cos_r, exact);
    float one_minus_avg = ar * (FON_C1 - FON_C2);
    vec3 rho_ms = rho * rho * (1.0 - one_minus_avg) / (1.0 - rho * one_minus_avg);
    vec3 ms = rho_ms * ((1.0 / (PI * (FON_C1 - FON_C2))) * ar * d_o * d_i * g.cos_i);
    return fon_single(g, r, rho) + ms;
}
