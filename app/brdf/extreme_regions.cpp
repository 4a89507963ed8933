// The probes of the stability report, one function a region.
#include "brdf/extreme_regions.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "base/numbers.h"
#include "base/parse.h"
#include "brdf/models.h"

namespace onlab {

namespace {

const double kDeg = kPi / 180;
// Distances from a singular point: 0, then 1e-7 to 1e-2.
const double kNear[] = {0, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2};
const double kSigmas[] = {0, 1e-8, 0.3, 0.7, 1.0, kPi / 2, 10, 1e6};
const double kPhis[] = {0, kPi / 3, kPi / 2, kPi, 1.5 * kPi};

Probe angles(double ti, double tr, double phi, double sigma, double rho)
{
    const glm::dvec3 l = light_direction(ti), v = view_direction(tr, phi);
    return {l, v, sigma, rho, l, v};
}

std::vector<double> coarse_thetas()
{
    std::vector<double> t;
    for (int d = 0; d <= 85; d += 5)
        t.push_back(d * kDeg);
    t.push_back(89.9 * kDeg);
    return t;
}

// The view, or the light, along the normal and 1e-7..1e-2 from it.
Region view_along_normal(const std::vector<double>& thetas)
{
    Region view{"view along the normal",
                "theta_r = 0 and 1e-7..1e-2: the view's tangent projection vanishes (cos phi "
                "undefined, beta = 0)",
                {}};
    for (double d : kNear)
        for (double t : thetas)
            for (double phi : kPhis)
                for (double s : kSigmas)
                    view.probes.push_back(angles(t, d, phi, s, 0.8));
    return view;
}

Region light_along_normal(const std::vector<double>& thetas)
{
    Region light{"light along the normal",
                 "theta_i = 0 and 1e-7..1e-2: the light's projection vanishes",
                 {}};
    for (double d : kNear)
        for (double t : thetas)
            for (double phi : kPhis)
                for (double s : kSigmas)
                    light.probes.push_back(angles(d, t, phi, s, 0.8));
    return light;
}

Region both_along_normal()
{
    Region both{"both along the normal", "theta_i, theta_r both 0 and 1e-7..1e-2", {}};
    for (double a : kNear)
        for (double b : kNear)
            for (double phi : kPhis)
                for (double s : kSigmas)
                    both.probes.push_back(angles(a, b, phi, s, 0.8));
    return both;
}

Region long_unit_vectors(const std::vector<double>& thetas)
{
    Region ulp{"N.L, N.V a few ULP above 1",
               "unit vectors that rounding left 1 to 8 float ULP long, as normalised interpolated "
               "normals are: acos and sqrt(1 - x^2) see x > 1",
               {}};
    for (int k : {1, 2, 4, 8}) {
        const double z = 1.0 + k * std::ldexp(1.0, -23); // float-exact
        for (double t : thetas)
            for (double phi : kPhis)
                for (double s : kSigmas) {
                    const glm::dvec3 l_long(0, 0, z), v_unit = view_direction(t, phi);
                    ulp.probes.push_back({l_long, v_unit, s, 0.8, {0, 0, 1}, v_unit});
                    const glm::dvec3 l_unit = light_direction(t);
                    ulp.probes.push_back({l_unit, l_long, s, 0.8, l_unit, {0, 0, 1}});
                    ulp.probes.push_back({l_long, l_long, s, 0.8, {0, 0, 1}, {0, 0, 1}});
                    // off-axis: a unit direction scaled by 1 + k ULP
                    const glm::dvec3 l_off = light_direction(t) * z;
                    ulp.probes.push_back({l_off, v_unit, s, 0.8, light_direction(t), v_unit});
                }
    }
    return ulp;
}

Region both_grazing()
{
    Region grazing{
        "both grazing (beta -> pi/2)",
        "theta_i, theta_r at 90 deg minus 1e-7..1e-2 rad: tan(beta) -> inf, cos(theta_i) -> 0",
        {}};
    for (double a : kNear)
        for (double b : kNear)
            for (double phi : kPhis)
                for (double s : kSigmas) {
                    if (a == 0 && b == 0)
                        continue; // exactly 90/90 is the next region's
                    grazing.probes.push_back(angles(kPi / 2 - a, kPi / 2 - b, phi, s, 0.8));
                }
    return grazing;
}

Region at_and_below_horizon(const std::vector<double>& thetas)
{
    Region horizon{
        "theta = 90 deg exactly, and below the horizon",
        "N.L = 0 exactly (0 * inf), N.L < 0 and N.V < 0 (interpolated normals at silhouettes)",
        {}};
    const glm::dvec3 l_horizon(1, 0, 0);
    for (double t : thetas)
        for (double phi : kPhis)
            for (double s : kSigmas) {
                const glm::dvec3 v = view_direction(t, phi);
                horizon.probes.push_back({l_horizon, v, s, 0.8, l_horizon, v});
                horizon.probes.push_back({v,
                                          {std::cos(phi), std::sin(phi), 0},
                                          s,
                                          0.8,
                                          v,
                                          {std::cos(phi), std::sin(phi), 0}});
                for (double below : {1e-6, 1e-3, 0.1, 0.5}) {
                    horizon.probes.push_back(angles(kPi / 2 + below, t, phi, s, 0.8));
                    horizon.probes.push_back(angles(t, kPi / 2 + below, phi, s, 0.8));
                }
            }
    horizon.probes.push_back({l_horizon, l_horizon, 1.0, 0.8, l_horizon, l_horizon});
    return horizon;
}

Region sigma_extremes(const std::vector<double>& thetas)
{
    Region sigma{
        "sigma extremes", "sigma = 0, 1e-8, pi/2, 10, 1e6 and 1e20 (sigma^2 overflows float)", {}};
    for (double s : {0.0, 1e-8, kPi / 2, 10.0, 1e6, 1e20})
        for (double ti : thetas)
            for (double tr : thetas)
                for (double phi : kPhis)
                    sigma.probes.push_back(angles(ti, tr, phi, s, 0.8));
    return sigma;
}

Region phi_extremes(const std::vector<double>& thetas)
{
    Region phi{
        "phi = 0, pi and outside [0, 2 pi]", "phi in {0, pi, -pi, 2 pi, 3 pi, -100, 100}", {}};
    for (double p : {0.0, kPi, -kPi, 2 * kPi, 3 * kPi, -100.0, 100.0})
        for (double ti : thetas)
            for (double tr : thetas)
                for (double s : {0.0, 0.3, 1.0, kPi / 2})
                    phi.probes.push_back(angles(ti, tr, p, s, 0.8));
    return phi;
}

Region rho_extremes(const std::vector<double>& thetas)
{
    Region rho{"rho = 0 and rho = 1", "the albedo's ends (L2 goes with rho^2)", {}};
    for (double r : {0.0, 1.0})
        for (double ti : thetas)
            for (double tr : thetas)
                for (double p : kPhis)
                    for (double s : {0.0, 0.3, 1.0, kPi / 2})
                        rho.probes.push_back(angles(ti, tr, p, s, r));
    return rho;
}

Region negative_l1()
{
    Region negative{
        "L1 negative (sigma > 0.66, grazing back-scatter)",
        "theta_i, theta_r in [80, 90) deg, phi = pi: L1 < 0 there, and the sum is clamped",
        {}};
    for (double ti = 80; ti < 90; ti += 0.5)
        for (double tr = 80; tr < 90; tr += 0.5)
            for (double s : {0.67, 0.8, 1.0, 1.2, kPi / 2})
                negative.probes.push_back(angles(ti * kDeg, tr * kDeg, kPi, s, 1.0));
    return negative;
}

Region lut_edges(const std::vector<double>& thetas)
{
    Region lut{"lookup-table edges, corner, diagonal",
               "cos at the table's ends (0 and 1), both near 0 (the singular corner), theta_i = "
               "theta_r +- 1e-4 (the alpha/beta kink), the chapter's texel positions 2x/512 - 1",
               {}};
    for (double ti : thetas)
        for (double s : {0.3, 1.0, kPi / 2})
            for (double p : {0.0, kPi / 2}) {
                lut.probes.push_back(angles(ti, ti, p, s, 1.0));
                lut.probes.push_back(angles(ti, ti + 1e-4, p, s, 1.0));
                lut.probes.push_back(angles(ti + 1e-4, ti, p, s, 1.0));
                lut.probes.push_back(angles(ti, 0, p, s, 1.0));
                lut.probes.push_back(angles(ti, kPi / 2, p, s, 1.0));
            }
    for (int x = 256; x <= 512; x += 8) // VdotN = 2x/512 - 1 and half a texel on
        for (double half : {0.0, 0.5})
            for (double tr : thetas) {
                const double c = std::min(1.0, 2 * (x + half) / 512 - 1);
                lut.probes.push_back(angles(std::acos(c), tr, 0, 1.0, 1.0));
            }
    return lut;
}

Region denormal_inputs(const std::vector<double>& thetas)
{
    Region tiny{
        "denormal inputs", "float-subnormal direction components, sigma and rho (1e-40)", {}};
    for (double t : thetas)
        for (double s : {1e-40, 0.5}) {
            const glm::dvec3 v = view_direction(t, 0.5);
            tiny.probes.push_back({{1e-40, 0, 1}, v, s, 0.8, {0, 0, 1}, v});
            tiny.probes.push_back(
                {light_direction(t), {1e-40, 1e-40, 1}, s, 0.8, light_direction(t), {0, 0, 1}});
            tiny.probes.push_back({light_direction(t), v, s, 1e-40, light_direction(t), v});
        }
    return tiny;
}

} // namespace

std::vector<Region> extreme_regions()
{
    const std::vector<double> thetas = coarse_thetas();
    return {view_along_normal(thetas),
            light_along_normal(thetas),
            both_along_normal(),
            long_unit_vectors(thetas),
            both_grazing(),
            at_and_below_horizon(thetas),
            sigma_extremes(thetas),
            phi_extremes(thetas),
            rho_extremes(thetas),
            negative_l1(),
            lut_edges(thetas),
            denormal_inputs(thetas)};
}

bool beyond_domain(const Probe& p) { return !(p.sigma >= 0 && p.sigma <= kMaxSigma); }

} // namespace onlab
