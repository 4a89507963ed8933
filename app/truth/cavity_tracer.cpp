// The V-cavity tracer's geometry.
//
// A cavity of slope theta_a (s = sin, c = cos) and azimuth phi_a is traced in its cross-section,
// the plane of the slope direction d = (cos phi_a, sin phi_a, 0) and the macro normal z: the
// cavity is infinitely long, so where a ray meets a facet depends only on its direction's
// projection (w_u, w_z) = (w.d, w.z). The facets have length 1: facet A runs from the rim (-c, 0)
// down to the apex (0, -s) with normal n_A = (s, c) (the facet at (theta_a, phi_a)), facet B is
// its mirror image u -> -u (the facet at phi_a + pi). A point on a facet is its distance r from
// the apex, r in [0, 1]. A hit on B is traced as a hit on A with the u components of every
// direction negated, so all formulas below are written for facet A alone.
#include "truth/cavity_tracer.h"

#include <algorithm>

namespace onlab::truth::detail {

namespace {

// A ray from the direction w (unit, w_z >= 0) crossing the opening at the fraction xi of its
// width (0 at the rim of A, 1 at the rim of B) meets the facet A if xi < (n_A.w)+ / ((n_A.w)+ +
// (n_B.w)+): the opening splits in proportion to the facets' visible projections. `sign` is -1
// where the hit is on B (mirrored to A). ok is false only for a ray lying in the macro plane along
// the groove (both n.w <= 0), which meets no facet: a set of measure zero.
struct Entry {
    double r, sign;
    bool ok;
};

Entry enter(const Cavity& k, double w_u, double w_z, double xi)
{
    const double na = k.s * w_u + k.c * w_z, nb = k.c * w_z - k.s * w_u;
    const double a = std::max(na, 0.0), b = std::max(nb, 0.0);
    if (!(a > 0) && !(b > 0))
        return {0, 1, false};
    const bool on_a = xi * b < (1 - xi) * a; // implies a > 0; its negation with 1 - xi > 0, b > 0
    const double n = on_a ? na : nb, x = on_a ? xi : 1 - xi;
    // The entry at u0 = c (2x - 1) meets A where 1 - r = (u0 + c) w_z / (n_A.w); r >= 0 holds
    // exactly (x is below the split), the clamp only catches rounding at the split itself.
    const double r = std::clamp(1 - 2 * x * k.c * w_z / n, 0.0, 1.0);
    return {r, on_a ? 1.0 : -1.0, true};
}

// n_A.l where the point r of facet A sees the light (l_u, l_z), else 0. The ray from the point
// reaches the macro plane at u = -c r + s (1 - r) l_u / l_z; it is not blocked by B if that is <= c
// (it cannot leave past A's own rim while n_A.l > 0). Multiplied out: no division by l_z.
double lit_cosine(const Cavity& k, double r, double l_u, double l_z)
{
    const double nl = k.s * l_u + k.c * l_z;
    if (!(nl > 0))
        return 0;
    return k.s * (1 - r) * l_u <= k.c * (1 + r) * l_z ? nl : 0;
}

// A cosine-weighted bounce from the point r of A: true with r set to the point of B it hits (then
// traced as A, mirrored), false if it leaves through the opening. With the apex O, the point P and
// the hit Q, the triangle's angles are gamma = pi - 2 theta_a at O and psi at P (between the ray
// and the facet towards O); the law of sines gives |OQ| = r sin(psi) / sin(gamma + psi), a hit if
// sin(gamma + psi) > 0 and |OQ| <= 1. With the direction x along the facet (towards O) and z along
// n_A, sin(gamma + psi) is proportional to 2 s c x + (s^2 - c^2) z.
bool bounce(const Cavity& k, double& r, Rng& rng)
{
    const DiskPoint w = cosine_direction(rng);
    const double d = 2 * k.s * k.c * w.x + (k.s - k.c) * (k.s + k.c) * w.z;
    if (!(d > r * w.z))
        return false;
    r = r * w.z / d;
    return true;
}

// Below rho = 1 a path stops once what it could still add is below this: every later term is at
// most rho/pi rho^k, so after k bounces at most rho^(k+1) / (1 - rho) / pi remains. 1e-12 is far
// below any standard error these estimates reach (>= 1e-7 at 1e10 samples).
constexpr double kRemainderBound = 1e-12;

} // namespace

BounceLimit bounce_limit(double rho, std::uint32_t max_bounces)
{
    if (rho <= 0)
        return {0, false};
    if (rho >= 1)
        return {max_bounces, true};
    // rho^(k+1) / (1 - rho) < bound  <=>  k + 1 > log(bound (1 - rho)) / log(rho)
    const double k = std::ceil(std::log(kRemainderBound * (1 - rho)) / std::log(rho));
    if (k >= double(max_bounces))
        return {max_bounces, true};
    return {std::uint32_t(std::max(k, 0.0)), false};
}

Sample trace_view(const Cavity& k, double l_u, double l_z, double v_u, double v_z, double rho,
                  const BounceLimit& limit, Rng& rng)
{
    const double xi = rng.uniform();
    if (k.s == 0) {
        // The flat surface: nothing to shadow, mask or hit; the general path agrees but divides
        // by v_z, which is 0 at grazing view.
        const double one = rho / kPi * std::max(l_z, 0.0);
        return {one, one, one, false};
    }
    const Entry e = enter(k, v_u, v_z, xi);
    if (!e.ok)
        return {0, 0, 0, false};
    double r = e.r, lu = e.sign * l_u;
    const double one = rho / kPi * lit_cosine(k, r, lu, l_z);
    double two = one, all = one, throughput = 1;
    for (std::uint32_t b = 0; b < limit.count; ++b) {
        if (!bounce(k, r, rng))
            return {one, two, all, false};
        lu = -lu; // on the other facet
        throughput *= rho;
        all += throughput * rho / kPi * lit_cosine(k, r, lu, l_z);
        if (b == 0)
            two = all;
    }
    return {one, two, all, limit.is_cap};
}

Sample trace_light(const Cavity& k, double l_u, double l_z, double rho, const BounceLimit& limit,
                   Rng& rng)
{
    const double xi = rng.uniform();
    if (k.s == 0)
        return {rho, rho, rho, false};
    const Entry e = enter(k, l_u, l_z, xi);
    if (!e.ok)
        return {0, 0, 0, false};
    double r = e.r, throughput = rho;
    // The first reflection is not one of the limit's inter-reflections, so that rho = 0 (none)
    // still reflects (nothing).
    if (!bounce(k, r, rng))
        return {rho, rho, rho, false};
    for (std::uint32_t b = 0; b < limit.count; ++b) {
        throughput *= rho;
        if (!bounce(k, r, rng))
            return {0, b == 0 ? throughput : 0, throughput, false};
    }
    return {0, 0, 0, limit.is_cap};
}

} // namespace onlab::truth::detail
