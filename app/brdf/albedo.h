// Directional albedo E(theta_i) = integral of f_r cos(theta_r) over the hemisphere of views: the
// energy a model reflects from a directional light, 1 at most for a surface that loses nothing
// (the white furnace, rho = 1).
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "brdf/models.h"

namespace onlab {

// Gauss-Legendre nodes and weights on [-1, 1] (Newton's iteration on P_n; exact for polynomials
// of degree 2n - 1).
struct GaussLegendre {
    std::vector<double> x, w;
};
GaussLegendre gauss_legendre(int n);

struct Albedo {
    double value; // with 2n points a side on every piece
    double error; // |value - the same with n points|: a bound, since the 2n rule is far closer
};

// Lr/E0 of a model for unit directions l, v (normal +z), as every model returns.
using Radiance = std::function<double(const glm::dvec3& l, const glm::dvec3& v)>;

// E(theta_i) = (1 / cos theta_i) * integral of Lr/E0 cos(theta_r) sin(theta_r) dtheta_r dphi,
// theta_i in [0, pi/2). The product rule runs on the pieces where every model here is smooth:
// theta_r on either side of theta_i (alpha and beta, max(cos_i, cos_r) swap there), phi on
// either side of pi/2 (where cos(phi), and so s, changes sign), and phi over [0, pi] only, twice,
// since the models are isotropic (phi and -phi are the same configuration).
Albedo directional_albedo(const Radiance& radiance, double theta_i, int n = 24);

// The same quadrature with every node evaluated in one call: Lr/E0 at each (l, v) pair, in order
// (the GL evaluator draws them in one batch). The per-point overload above runs through it, so
// the CPU and the GL albedo (onlab albedo --backend gl) share one quadrature.
using RadianceBatch = std::function<std::vector<double>(
    const std::vector<std::pair<glm::dvec3, glm::dvec3>>& light_view)>;
Albedo directional_albedo_batched(const RadianceBatch& radiance, double theta_i, int n = 24);
Albedo directional_albedo(const Model& m, double theta_i, double sigma, double rho, int n = 24);

} // namespace onlab
