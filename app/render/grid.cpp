// Grid layout and tessellation choice.
#include "render/grid.h"

#include <algorithm>
#include <cmath>

namespace onlab {

glm::dvec3 grid_light_direction(const GridScene& scene)
{
    const double t = scene.light_theta_deg * M_PI / 180.0;
    const double p = scene.light_phi_deg * M_PI / 180.0;
    return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

std::vector<SpherePlacement> layout_grid(int rows, int columns, int width, int height)
{
    const double cell = std::min(double(width) / columns, double(height) / rows);
    const double x0 = 0.5 * (width - cell * columns);
    const double y0 = 0.5 * (height - cell * rows);
    std::vector<SpherePlacement> out;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c)
            out.push_back({{x0 + (c + 0.5) * cell, y0 + (rows - r - 0.5) * cell},
                           0.44 * cell, r, c});
    return out;
}

int sphere_segments_for_radius(double radius_px)
{
    const double max_sag_px = 0.25;
    if (radius_px <= max_sag_px)
        return 8;
    const int n = static_cast<int>(std::ceil(M_PI / std::acos(1.0 - max_sag_px / radius_px)));
    return std::clamp(n + (n & 1), 8, 1024);
}

} // namespace onlab
