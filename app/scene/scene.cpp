// The scene model: difference rows and the light in the camera frame.
#include "scene/scene.h"

#include <algorithm>
#include <cmath>

#include "base/numbers.h"

namespace onlab {

bool GridScene::shows_difference(int row) const
{
    return std::find(difference_rows.begin(), difference_rows.end(), row) != difference_rows.end();
}

glm::dvec3 grid_light_direction(const GridScene& scene)
{
    const double t = scene.light_theta_deg * kPi / 180.0;
    const double p = scene.light_phi_deg * kPi / 180.0;
    const glm::dvec3 world(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
    // The camera orbits by yaw (about the up axis) then pitch; view space is its inverse.
    const double yaw = scene.camera_yaw_deg * kPi / 180, pitch = scene.camera_pitch_deg * kPi / 180;
    const glm::dvec3 a(std::cos(yaw) * world.x - std::sin(yaw) * world.z, world.y,
                       std::sin(yaw) * world.x + std::cos(yaw) * world.z);
    return {a.x, std::cos(pitch) * a.y - std::sin(pitch) * a.z,
            std::sin(pitch) * a.y + std::cos(pitch) * a.z};
}

} // namespace onlab
