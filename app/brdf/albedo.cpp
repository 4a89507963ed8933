// Directional albedo by product Gauss-Legendre quadrature on smooth pieces.
#include "brdf/albedo.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "base/numbers.h"

namespace onlab {

GaussLegendre gauss_legendre(int n)
{
    GaussLegendre g;
    g.x.resize(n);
    g.w.resize(n);
    for (int i = 0; i < (n + 1) / 2; ++i) {
        // Tricomi's estimate of the i-th root, then Newton on P_n(x) by the three-term recurrence.
        double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
        double dp = 0;
        for (int iter = 0; iter < 100; ++iter) {
            double p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1); // P_n' from P_n = p1 and P_(n-1) = p0
            const double dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-16)
                break;
        }
        g.x[i] = -x;
        g.x[n - 1 - i] = x;
        g.w[i] = g.w[n - 1 - i] = 2 / ((1 - x * x) * dp * dp);
    }
    return g;
}

namespace {

// The nodes of the integral of Lr/E0 cos(theta_r) over the hemisphere, `rule` on each piece:
// their (l, v) appended to `nodes`, their weights to `weights`.
void hemisphere_nodes(double theta_i, const GaussLegendre& rule,
                      std::vector<std::pair<glm::dvec3, glm::dvec3>>& nodes,
                      std::vector<double>& weights)
{
    const glm::dvec3 l = light_direction(theta_i);
    const double theta_edges[] = {0.0, theta_i, kPi / 2};
    const double phi_edges[] = {0.0, kPi / 2, kPi};
    for (int a = 0; a < 2; ++a) {
        const double t0 = theta_edges[a], t1 = theta_edges[a + 1];
        if (!(t1 > t0))
            continue; // theta_i = 0: one piece
        for (int b = 0; b < 2; ++b) {
            const double p0 = phi_edges[b], p1 = phi_edges[b + 1];
            for (size_t i = 0; i < rule.x.size(); ++i) {
                const double theta_r = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * rule.x[i];
                const double wt =
                    0.5 * (t1 - t0) * rule.w[i] * std::cos(theta_r) * std::sin(theta_r);
                for (size_t j = 0; j < rule.x.size(); ++j) {
                    const double phi = 0.5 * (p0 + p1) + 0.5 * (p1 - p0) * rule.x[j];
                    const double wp = 0.5 * (p1 - p0) * rule.w[j];
                    nodes.emplace_back(l, view_direction(theta_r, phi));
                    weights.push_back(wt * wp);
                }
            }
        }
    }
}

// Sum of weights[k] * values[first + k], in order.
double weighted_sum(const std::vector<double>& weights, const std::vector<double>& values,
                    size_t first)
{
    double sum = 0;
    for (size_t k = 0; k < weights.size(); ++k)
        sum += weights[k] * values[first + k];
    return 2 * sum; // phi over [pi, 2 pi] mirrors [0, pi]
}

} // namespace

Albedo directional_albedo(const Radiance& radiance, double theta_i, int n)
{
    return directional_albedo_batched(
        [&](const std::vector<std::pair<glm::dvec3, glm::dvec3>>& light_view) {
            std::vector<double> values;
            values.reserve(light_view.size());
            for (const auto& [l, v] : light_view)
                values.push_back(radiance(l, v));
            return values;
        },
        theta_i, n);
}

Albedo directional_albedo_batched(const RadianceBatch& radiance, double theta_i, int n)
{
    if (!(theta_i >= 0 && theta_i < kPi / 2))
        throw std::invalid_argument("directional_albedo: theta_i " + std::to_string(theta_i) +
                                    " outside [0, pi/2)");
    // Built anew in every call: a small share of the call's 20 n^2 evaluations
    // (docs/albedo-quadrature.md has the figures).
    const GaussLegendre coarse = gauss_legendre(n), fine = gauss_legendre(2 * n);
    std::vector<std::pair<glm::dvec3, glm::dvec3>> nodes;
    std::vector<double> w_fine, w_coarse;
    hemisphere_nodes(theta_i, fine, nodes, w_fine);
    hemisphere_nodes(theta_i, coarse, nodes, w_coarse);
    const std::vector<double> values = radiance(nodes);
    if (values.size() != nodes.size())
        throw std::logic_error("directional_albedo_batched: a value per node expected");
    const double cos_i = std::cos(theta_i);
    const double e_fine = weighted_sum(w_fine, values, 0) / cos_i;
    const double e_coarse = weighted_sum(w_coarse, values, w_fine.size()) / cos_i;
    return {e_fine, std::abs(e_fine - e_coarse)};
}

Albedo directional_albedo(const Model& m, double theta_i, double sigma, double rho, int n)
{
    return directional_albedo(
        [&](const glm::dvec3& l, const glm::dvec3& v) {
            return evaluate(m, {0, 0, 1}, l, v, sigma, rho);
        },
        theta_i, n);
}

} // namespace onlab
