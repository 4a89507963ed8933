// Fujii's improved Oren-Nayar model and the energy-preserving Oren-Nayar model, in C++, function
// for function with glsl/brdf/eon.glsl. Like app/brdf/oren_nayar.h: one template over the scalar
// type (double is the reference, float mirrors the GPU), every model returns Lr/E0 =
// f_r * cos(theta_i) in 1/sr, unclamped. Roughness is Fujii's r in [0, 1], carried in
// Roughness::fon_r with A in Roughness::fon_a (on_roughness() maps the 1994 sigma to it, see
// docs/roughness.md; fon_roughness() takes r directly).
#pragma once

#include "base/numbers.h"
#include "brdf/oren_nayar.h"

namespace onlab::brdf {

// 2/3 - 28/(15 pi): the average albedo of FON is A (1 + c2 r) (Portsmouth et al. 2025, eq. 9).
template <typename T> constexpr T kFonC2 = T(2) / T(3) - T(28) / (T(15) * T(kPi));

// cos(theta_i) * s/t of FON, where t = max(cos_i, cos_r) if s > 0 and 1 otherwise; written as
// s * (cos_i / t) so that grazing light and view (t -> 0) never divide by a vanishing t.
template <typename T> T fon_cos_s_over_t(const Geometry<T>& g)
{
    return g.s > T(0) ? g.s * (g.cos_i / std::max(g.cos_i, g.cos_r)) : g.s * g.cos_i;
}

// Fujii 2013, "A tiny improvement of Oren-Nayar reflectance model" (FON), as normalised by
// Portsmouth, Kutz and Hill 2025: f_r = rho/pi * A (1 + r s/t), A = 1 / (1 + (1/2 - 2/(3 pi)) r).
// No trigonometry; never negative for r <= 1, since s >= -1 where t = 1. Of a lit point
// (g.cos_i > 0); at r = 0 this is rho/pi * 1 * cos_i, bit for bit Lambert.
template <typename T> T fon_single(const Geometry<T>& g, const Roughness<T>& r, T rho)
{
    return rho / T(kPi) * r.fon_a * (g.cos_i + r.fon_r * fon_cos_s_over_t(g));
}

template <typename T>
T fujii(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, const Roughness<T>& r, T rho)
{
    const Geometry<T> g = on_geometry(n, l, v);
    if (!(g.cos_i > T(0)))
        return T(0);
    return fon_single(g, r, rho);
}

// FON's directional albedo is E(mu) = 1 - A r D(mu), with the deficit D(mu) = c1 - G(mu)/pi
// (Portsmouth et al. 2025, eq. 8). Written as the deficit so that the multiple-scattering lobe
// below needs no epsilon: r cancels exactly, and 1 - E never loses its digits to cancellation.
// mu is clamped to [0, 1]: a cosine that rounds above 1 would make sin(theta) NaN.
template <typename T> T fon_albedo_deficit_exact(T mu)
{
    mu = std::clamp(mu, T(0), T(1));
    const T si = safe_sqrt((T(1) - mu) * (T(1) + mu));
    // (si / mu) (1 - si^3) is inf * 0 at mu = 0; equal to si mu (1 + si + si^2) / (1 + si),
    // since 1 - si = mu^2 / (1 + si). acos(mu) as atan2(si, mu): accurate near mu = 1.
    const T g = si * (on_angle(si, mu) - si * mu) +
                T(2) / T(3) * (si * mu * (T(1) + si + si * si) / (T(1) + si) - si);
    return kFonC1<T> - g / T(kPi);
}

// The published polynomial fit of G/pi in 1 - mu (Portsmouth et al. 2025, listing 1).
template <typename T> T fon_albedo_deficit_approx(T mu)
{
    const T m = T(1) - std::clamp(mu, T(0), T(1));
    const T g_over_pi =
        m * (T(0.0571085289) + m * (T(0.491881867) + m * (T(-0.332181442) + m * T(0.0714429953))));
    return kFonC1<T> - g_over_pi;
}

// The deficit of eon (exact) or eon-approx, never below 0: the fit overshoots c1 by 4.6e-4 at
// mu = 0, which would make E exceed 1 there (and the exact form can round below 0 at mu = 0).
template <typename T> T fon_albedo_deficit(T mu, bool exact)
{
    return std::max(exact ? fon_albedo_deficit_exact(mu) : fon_albedo_deficit_approx(mu), T(0));
}

template <typename T> T fon_albedo(T mu, const Roughness<T>& r, bool exact)
{
    return T(1) - r.fon_a * r.fon_r * fon_albedo_deficit(mu, exact);
}

// Portsmouth, Kutz and Hill 2025, "EON: A practical energy-preserving rough diffuse BRDF",
// JCGT 14(1): FON plus the lobe that returns the energy FON loses,
//   f_ms = rho_ms/pi (1 - E(mu_o)) (1 - E(mu_i)) / (1 - E_avg),
//   rho_ms = rho^2 E_avg / (1 - rho (1 - E_avg)),  E_avg = A (1 + c2 r),
// with E exact (`exact`, model eon) or the fit (eon-approx). In deficits, 1 - E = A r D and
// 1 - E_avg = A r (c1 - c2), so f_ms = rho_ms/pi A r D_o D_i / (c1 - c2): finite and 0 at r = 0,
// where the published max(1e-7, ...) guards are not needed.
template <typename T>
T eon(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, const Roughness<T>& r, T rho,
      bool exact)
{
    const Geometry<T> g = on_geometry(n, l, v);
    if (!(g.cos_i > T(0)))
        return T(0);
    const T ar = r.fon_a * r.fon_r;
    const T d_i = fon_albedo_deficit(g.cos_i, exact);
    const T d_o = fon_albedo_deficit(g.cos_r, exact);
    const T one_minus_avg = ar * (kFonC1<T> - kFonC2<T>);
    const T rho_ms = rho * rho * (T(1) - one_minus_avg) / (T(1) - rho * one_minus_avg);
    const T ms = rho_ms / T(kPi) * ar * d_o * d_i / (kFonC1<T> - kFonC2<T>)*g.cos_i;
    return fon_single(g, r, rho) + ms;
}

} // namespace onlab::brdf
