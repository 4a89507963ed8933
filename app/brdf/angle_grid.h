// The sample sets over which models are compared: the dense grid of angles and roughness, and the
// visible normals of a sphere.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace onlab {

struct Angles {
    double theta_i, theta_r, phi, sigma, rho;
};

// theta in 5-degree steps plus points near the normal and near grazing (90 degrees included), phi
// over [0, 2 pi], sigma from 0 to pi/2, and two albedos (rho and rho^2 differ only if rho < 1).
std::vector<Angles> dense_angle_grid();

// Either direction further than this from the normal counts as grazing in reports.
constexpr double kGrazingDeg = 80.0;
bool near_grazing(const Angles& a);

// The visible points of a sphere under an orthographic camera (the view along +z): normals at the
// centres of a k x k grid over the disc, those inside it.
std::vector<glm::dvec3> disc_normals(int k);

} // namespace onlab
