// The dense grid of directions and roughness over which models are compared: theta in 5-degree
// steps plus points near the normal and near grazing (90 degrees included), phi over [0, 2 pi],
// sigma from 0 to pi/2, and two albedos (rho and rho^2 differ only if rho < 1).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace onlab {

struct Angles {
    double theta_i, theta_r, phi, sigma, rho;
};

std::vector<Angles> dense_angle_grid();

// Either direction further than this from the normal counts as grazing in reports.
constexpr double kGrazingDeg = 80.0;
bool near_grazing(const Angles& a);

} // namespace onlab
