// The shading models in C++, function for function with glsl/brdf/oren_nayar.glsl and
// glsl/brdf/chapter.glsl: same names, same argument order, written once over the scalar type
// so that the double instantiation is the reference and the float one mirrors the GPU.
//
// Every function returns Lr/E0 = f_r * cos(theta_i) in 1/sr for albedo rho, facet-slope standard
// deviation sigma (radians), surface normal n, unit direction to the light l and to the viewer v.
// The models are NOT clamped here; onlab::evaluate() clamps the sum at 0 for every model.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "base/numbers.h"

namespace onlab::brdf {

template <typename T> using Vec3 = glm::vec<3, T, glm::defaultp>;

// sqrt of a quantity that is >= 0 in exact arithmetic but can round below it.
template <typename T> T safe_sqrt(T x) { return std::sqrt(std::max(x, T(0))); }

// sigma^2 / (sigma^2 + k): sigma^2 overflows float past 1.8e19, and inf/inf is NaN.
template <typename T> T sigma2_ratio(T sigma, T k)
{
    const T s2 = std::min(sigma * sigma, T(1e30));
    return s2 / (s2 + k);
}

// The sigma-dependent constants, computed once per material (on the CPU for the sphere shader,
// per fragment only where sigma varies, as in eval): sigma^2 / (sigma^2 + k) for the paper's four
// k, and the roughness r in [0, 1] of Fujii's and the EON models with their A (app/brdf/eon.h).
template <typename T> struct Roughness {
    T r09, r13, r33, r57;
    T fon_r, fon_a;
};

// Fujii's r from the 1994 sigma (docs/roughness.md): r = B/A of eq. 47, the ratio at which the
// two models' lobes have the same shape where s > 0. It runs from 0 (sigma = 0) towards 0.9
// (sigma -> inf); the min only guards rounding.
template <typename T> T fon_r_from_sigma(T r09, T r33)
{
    return std::min(T(0.45) * r09 / (T(1) - T(0.5) * r33), T(1));
}

// Fujii 2013 / Portsmouth et al. 2025: A = 1 / (1 + (1/2 - 2/(3 pi)) r), the pi taken out.
template <typename T> constexpr T kFonC1 = T(0.5) - T(2) / (T(3) * T(kPi));
template <typename T> T fon_a(T fon_r) { return T(1) / (T(1) + kFonC1<T> * fon_r); }

template <typename T> Roughness<T> on_roughness(T sigma)
{
    Roughness<T> r;
    r.r09 = sigma2_ratio(sigma, T(0.09));
    r.r13 = sigma2_ratio(sigma, T(0.13));
    r.r33 = sigma2_ratio(sigma, T(0.33));
    r.r57 = sigma2_ratio(sigma, T(0.57));
    r.fon_r = fon_r_from_sigma(r.r09, r.r33);
    r.fon_a = fon_a(r.fon_r);
    return r;
}
// One copy of each, instantiated with the models in models.cpp: the renderer calls it too, and
// the copy the linker keeps must be the one built with the models' flags, which the coverage
// build optimises (app/brdf/CMakeLists.txt), not an unoptimised one from another layer.
extern template Roughness<double> on_roughness(double);
extern template Roughness<float> on_roughness(float);

// The same for a model given Fujii's r directly (the EON tests sweep r over [0, 1]).
template <typename T> Roughness<T> fon_roughness(T fon_r)
{
    Roughness<T> r{};
    r.fon_r = fon_r;
    r.fon_a = fon_a(fon_r);
    return r;
}

// theta in [0, pi/2] from its sine and cosine, a unit pair up to rounding. The GLSL evaluates it
// by a polynomial (the GL's atan is slower on llvmpipe, glsl/brdf/oren_nayar.glsl), within
// 2.5e-7 rad of this on unit pairs; here, in float as in double, it is std::atan2, which is
// scale-free where the polynomial is not.
template <typename T> T on_angle(T sin_t, T cos_t) { return std::atan2(sin_t, cos_t); }

// The angles of the 1994 paper, from vectors, robustly: the sines of theta_i and theta_r as the
// lengths of n x l and n x v, the tangent-plane projections' lengths (accurate near the normal,
// where acos(dot) loses half its digits), cos(phi_r - phi_i) from the normalised projections.
template <typename T> struct Geometry {
    T cos_i, sin_i; // light: cos(theta_i) clamped to [0, 1] (below the horizon reads as grazing)
    T cos_r, sin_r; // view: same
    T s;            // L.V - (N.L)(N.V) = sin(theta_i) sin(theta_r) cos(phi), exactly
    T cos_phi;      // cos(phi_r - phi_i); 0 where a projection vanishes (the model is continuous
                    // there: every term that uses it is multiplied by beta = 0)
};

template <typename T> Geometry<T> on_geometry(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v)
{
    const T n_l = glm::dot(n, l);
    const T n_v = glm::dot(n, v);
    const Vec3<T> lp = l - n * n_l;
    const Vec3<T> vp = v - n * n_v;
    Geometry<T> g;
    g.cos_i = std::clamp(n_l, T(0), T(1));
    g.cos_r = std::clamp(n_v, T(0), T(1));
    // |n x l| = |lp| for a unit n, without waiting for n.l (glsl/brdf/oren_nayar.glsl says why).
    const Vec3<T> n_x_l = glm::cross(n, l);
    const Vec3<T> n_x_v = glm::cross(n, v);
    const T ll = glm::dot(n_x_l, n_x_l);
    const T vv = glm::dot(n_x_v, n_x_v);
    g.sin_i = std::min(std::sqrt(ll), T(1));
    g.sin_r = std::min(std::sqrt(vv), T(1));
    g.s = glm::dot(lp, vp);
    // The floor keeps the quotient finite where a projection is (nearly) zero; |s| <= sqrt(ll*vv)
    // for a unit n (the clamp takes the rounding), so cos_phi only shrinks towards 0 there, where
    // beta = 0 makes the model independent of it.
    g.cos_phi = std::clamp(g.s / std::sqrt(std::max(ll * vv, T(1e-30))), T(-1), T(1));
    return g;
}

// Lambert 1760: rho/pi * cos(theta_i).
template <typename T> T lambert(const Vec3<T>& n, const Vec3<T>& l, T rho)
{
    return rho / T(kPi) * std::clamp(glm::dot(n, l), T(0), T(1));
}

// Oren & Nayar 1994, eq. 30 (L1: C1, C2 with both branches, C3) and eq. 39 (L2).
// Trigonometry only for the two angles themselves; cos(theta_i) is folded into tan(beta) and
// tan((alpha+beta)/2) so that grazing light (cos -> 0, tan -> inf) never forms 0 * inf.
template <typename T>
void on_full_terms(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, const Roughness<T>& r,
                   T rho, T& l1, T& l2)
{
    const Geometry<T> g = on_geometry(n, l, v);
    if (!(g.cos_i > T(0))) {
        l1 = l2 = T(0);
        return;
    }
    // alpha = max(theta_i, theta_r) is the angle of the smaller cosine.
    const bool light_is_alpha = g.cos_i <= g.cos_r;
    const T sin_a = light_is_alpha ? g.sin_i : g.sin_r;
    const T cos_a = light_is_alpha ? g.cos_i : g.cos_r;
    const T sin_b = light_is_alpha ? g.sin_r : g.sin_i;
    const T cos_b = light_is_alpha ? g.cos_r : g.cos_i; // >= cos_i > 0
    const T alpha = on_angle(sin_a, cos_a);
    const T beta = on_angle(sin_b, cos_b);

    const T r09 = r.r09;
    const T c1 = T(1) - T(0.5) * r.r33;
    const T two_b_pi = T(2) * beta / T(kPi);
    const T c2 = g.cos_phi >= T(0) ? T(0.45) * r09 * sin_a
                                   : T(0.45) * r09 * (sin_a - two_b_pi * two_b_pi * two_b_pi);
    const T four_ab = T(4) * alpha * beta / (T(kPi) * T(kPi));
    const T c3 = T(0.125) * r09 * four_ab * four_ab;
    const T cos_i_tan_b = g.cos_i * sin_b / cos_b;
    // tan((a+b)/2) = (sin a + sin b) / (cos a + cos b)
    const T cos_i_tan_half = g.cos_i * (sin_a + sin_b) / (cos_a + cos_b);

    l1 = rho / T(kPi) *
         (g.cos_i * c1 + g.cos_phi * c2 * cos_i_tan_b +
          (T(1) - std::abs(g.cos_phi)) * c3 * cos_i_tan_half);
    l2 = T(0.17) * rho * rho / T(kPi) * g.cos_i * r.r13 * (T(1) - g.cos_phi * two_b_pi * two_b_pi);
}

template <typename T>
T on_full(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, const Roughness<T>& r, T rho)
{
    T l1, l2;
    on_full_terms(n, l, v, r, rho, l1, l2);
    return l1 + l2;
}

template <typename T>
T on_full_l1(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, const Roughness<T>& r, T rho)
{
    T l1, l2;
    on_full_terms(n, l, v, r, rho, l1, l2);
    return l1;
}

// The same model with every angle-dependent factor read from onlab's one RGBA table
// (lut/full_lut.h) through `lut`, a bilinear sampler of texture coordinates returning the four
// channels: lut(s, t) and lut.size(). Indexed as on_simple_lut; cos phi and the sigma factors are
// arithmetic, and there is no trigonometry at all.
template <typename T, typename Sampler>
void on_full_lut_terms(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, const Roughness<T>& r,
                       T rho, const Sampler& lut, T& l1, T& l2)
{
    const Geometry<T> g = on_geometry(n, l, v);
    if (!(g.cos_i > T(0))) {
        l1 = l2 = T(0);
        return;
    }
    const T size = T(lut.size());
    const T u_r = std::sqrt(T(1) - g.cos_r), u_i = std::sqrt(T(1) - g.cos_i);
    const auto t =
        lut((u_r * (size - T(1)) + T(0.5)) / size, (u_i * (size - T(1)) + T(0.5)) / size);
    // The C2 factors hold cos(beta) tan(beta): cos_i / cos(beta) <= 1 makes it cos_i tan(beta).
    const T c2 = T(g.cos_phi >= T(0) ? t[0] : t[1]) * (g.cos_i / std::max(g.cos_i, g.cos_r));
    l1 = rho / T(kPi) *
         (g.cos_i * (T(1) - T(0.5) * r.r33) + T(0.45) * r.r09 * g.cos_phi * c2 +
          T(0.125) * r.r09 * (T(1) - std::abs(g.cos_phi)) * T(t[2]));
    l2 = T(0.17) * rho * rho / T(kPi) * g.cos_i * r.r13 * (T(1) - g.cos_phi * T(t[3]));
}

// Oren & Nayar 1994, eq. 47, the qualitative model: A with 0.33 (eq. 47), or with the footnote's
// 0.57 where `footnote`. max(0, cos phi) sin(alpha) tan(beta) = max(0, s) / max(cos_i, cos_r)
// exactly, since sin(alpha) sin(beta) = sin_i sin_r and cos(beta) = max(cos_i, cos_r): no
// trigonometry at all.
template <typename T>
T on_simple(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, const Roughness<T>& r, T rho,
            bool footnote)
{
    // s = L.V - (N.L)(N.V): the projections' product for a unit N, as the GLSL computes it.
    const T n_l = glm::dot(n, l), n_v = glm::dot(n, v);
    const T cos_i = std::clamp(n_l, T(0), T(1)), cos_r = std::clamp(n_v, T(0), T(1));
    if (!(cos_i > T(0)))
        return T(0);
    const T s = glm::dot(l, v) - n_l * n_v;
    const T a = T(1) - T(0.5) * (footnote ? r.r57 : r.r33);
    const T b = T(0.45) * r.r09;
    const T cos_b = std::max(cos_i, cos_r); // > 0 here
    return rho / T(kPi) * (cos_i * a + b * std::max(s, T(0)) * (cos_i / cos_b));
}

// The same model with sin(alpha) tan(beta) read from onlab's table (lut/sin_tan_lut.h) through
// `lut`, a bilinear sampler of texture coordinates: lut(s, t) and lut.size(). Indexed by
// u = sqrt(1 - cos) of (cos_r, cos_i), texel k holding u = k / (size - 1).
template <typename T, typename Sampler>
T on_simple_lut(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, const Roughness<T>& r, T rho,
                bool footnote, const Sampler& lut)
{
    const Geometry<T> g = on_geometry(n, l, v);
    if (!(g.cos_i > T(0)))
        return T(0);
    const T a = T(1) - T(0.5) * (footnote ? r.r57 : r.r33);
    const T b = T(0.45) * r.r09;
    const T size = T(lut.size());
    const T u_r = std::sqrt(T(1) - g.cos_r), u_i = std::sqrt(T(1) - g.cos_i);
    const T c = lut((u_r * (size - T(1)) + T(0.5)) / size, (u_i * (size - T(1)) + T(0.5)) / size);
    return rho / T(kPi) * g.cos_i * (a + b * std::max(g.cos_phi, T(0)) * c);
}

// ---- The chapter's two HLSL shaders, ported literally (see docs/chapter-errata.md) ----------

// psOrenNayarComplex. cDiffuse is the chapter's "rho/pi, diffuse colour"; PI is its 3.14159.
template <typename T>
T chapter_full(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, T sigma, T rho)
{
    const T PI = T(3.14159);
    const T cDiffuse = rho / T(kPi);
    const T alpha = std::max(std::acos(glm::dot(v, n)), std::acos(glm::dot(l, n)));
    const T beta = std::min(std::acos(glm::dot(v, n)), std::acos(glm::dot(l, n)));
    const T gamma = glm::dot(v - n * glm::dot(v, n), l - n * glm::dot(l, n));
    const T rough_sq = sigma * sigma;
    const T C1 = T(1) - T(0.5) * (rough_sq / (rough_sq + T(0.33)));
    T C2 = T(0.45) * (rough_sq / (rough_sq + T(0.09)));
    if (gamma >= T(0))
        C2 *= std::sin(alpha);
    else
        C2 *= (std::sin(alpha) - std::pow((T(2) * beta) / PI, T(3)));
    T C3 = (T(1) / T(8));
    C3 *= (rough_sq / (rough_sq + T(0.09)));
    C3 *= std::pow((T(4) * alpha * beta) / (PI * PI), T(2));
    const T A = gamma * C2 * std::tan(beta);
    const T B = (T(1) - std::abs(gamma)) * C3 * std::tan((alpha + beta) / T(2));
    return cDiffuse * std::max(T(0), glm::dot(n, l)) * (C1 + A + B);
}

// psOrenNayarSimple with UseLookUpTexture = false.
template <typename T>
T chapter_simple(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, T sigma, T rho)
{
    const T cDiffuse = rho / T(kPi);
    const T gamma = glm::dot(v - n * glm::dot(v, n), l - n * glm::dot(l, n));
    const T rough_sq = sigma * sigma;
    const T A = T(1) - T(0.5) * (rough_sq / (rough_sq + T(0.57)));
    const T B = T(0.45) * (rough_sq / (rough_sq + T(0.09)));
    const T alpha = std::max(std::acos(glm::dot(v, n)), std::acos(glm::dot(l, n)));
    const T beta = std::min(std::acos(glm::dot(v, n)), std::acos(glm::dot(l, n)));
    const T C = std::sin(alpha) * std::tan(beta);
    const T final_ = (A + B * std::max(T(0), gamma) * C);
    return cDiffuse * std::max(T(0), glm::dot(n, l)) * final_;
}

// psOrenNayarSimple with UseLookUpTexture = true (chapter_simple and this are the GLSL's
// chapter_simple_switch with use_lut false and true): the chapter's table, sampled at
// ((VdotN + 1)/2, (LdotN + 1)/2) through `texSinTanLookup` (see on_simple_lut).
template <typename T, typename Sampler>
T chapter_simple_lut(const Vec3<T>& n, const Vec3<T>& l, const Vec3<T>& v, T fRoughness, T rho,
                     const Sampler& texSinTanLookup)
{
    const T cDiffuse = rho / T(kPi);
    const T gamma = glm::dot(v - n * glm::dot(v, n), l - n * glm::dot(l, n));
    const T rough_sq = fRoughness * fRoughness;
    const T A = T(1) - T(0.5) * (rough_sq / (rough_sq + T(0.57)));
    const T B = T(0.45) * (rough_sq / (rough_sq + T(0.09)));
    const T VdotN = glm::dot(v, n);
    const T LdotN = glm::dot(l, n);
    const T C = texSinTanLookup((VdotN + T(1)) / T(2), (LdotN + T(1)) / T(2));
    const T final_ = (A + B * std::max(T(0), gamma) * C);
    return cDiffuse * std::max(T(0), glm::dot(n, l)) * final_;
}

} // namespace onlab::brdf
