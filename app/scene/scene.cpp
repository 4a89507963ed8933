// Grid layout and tessellation choice.
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace onlab {

bool GridScene::shows_difference(int row) const
{
    return std::find(difference_rows.begin(), difference_rows.end(), row) != difference_rows.end();
}

glm::dvec3 grid_light_direction(const GridScene& scene)
{
    const double t = scene.light_theta_deg * M_PI / 180.0;
    const double p = scene.light_phi_deg * M_PI / 180.0;
    const glm::dvec3 world(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
    // The camera orbits by yaw (about the up axis) then pitch; view space is its inverse.
    const double yaw = scene.camera_yaw_deg * M_PI / 180,
                 pitch = scene.camera_pitch_deg * M_PI / 180;
    const glm::dvec3 a(std::cos(yaw) * world.x - std::sin(yaw) * world.z, world.y,
                       std::sin(yaw) * world.x + std::cos(yaw) * world.z);
    return {a.x, std::cos(pitch) * a.y - std::sin(pitch) * a.z,
            std::sin(pitch) * a.y + std::cos(pitch) * a.z};
}

glm::dvec2 label_bands(int width, int height)
{
    return {std::clamp(0.14 * width, 60.0, 200.0), std::clamp(0.06 * height, 18.0, 48.0)};
}

std::vector<SphereDraw> scene_draws(const GridScene& scene, int width, int height, bool with_why)
{
    std::vector<SphereDraw> draws;
    if (scene.grid && !scene.rows.empty() && !scene.sigmas.empty()) {
        for (const SpherePlacement& s : layout_grid(scene, width, height)) {
            Model model = scene.rows[s.row];
            std::string why;
            const auto cell = scene.cell_models.find({s.row, s.column});
            if (cell != scene.cell_models.end()) {
                model = cell->second.first;
                if (with_why)
                    why = cell->second.second;
            } else if (with_why) {
                why = scene.row_source + " row " + std::to_string(s.row) + ", sigma column " +
                      std::to_string(s.column);
            }
            draws.push_back({s.center_px, s.radius_px, model, scene.sigmas[s.column], scene.rho,
                             scene.shows_difference(s.row), why});
        }
    }
    for (const FreeSphere& f : scene.spheres)
        draws.push_back({{f.center.x * width, (1.0 - f.center.y) * height},
                         f.radius * height,
                         f.model,
                         f.sigma,
                         f.rho,
                         false,
                         with_why ? f.why : std::string()});
    return draws;
}

std::vector<SpherePlacement> layout_grid(const GridScene& scene, int width, int height)
{
    const int inset = static_cast<int>(std::min(scene.left_inset_px, 0.6 * width));
    std::vector<SpherePlacement> spheres =
        layout_grid(static_cast<int>(scene.rows.size()), static_cast<int>(scene.sigmas.size()),
                    width - inset, height, scene.labels);
    for (SpherePlacement& s : spheres)
        s.center_px.x += inset;
    return spheres;
}

std::vector<SpherePlacement> layout_grid(int rows, int columns, int width, int height, bool labels)
{
    const glm::dvec2 band = labels ? label_bands(width, height) : glm::dvec2(0, 0);
    const double w = width - band.x, h = height - band.y;
    const double cell = std::min(w / columns, h / rows);
    const double x0 = band.x + 0.5 * (w - cell * columns);
    const double y0 = 0.5 * (h - cell * rows);
    std::vector<SpherePlacement> out;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c)
            out.push_back(
                {{x0 + (c + 0.5) * cell, y0 + (rows - r - 0.5) * cell}, 0.44 * cell, r, c});
    return out;
}

std::vector<Label> grid_labels(const GridScene& scene, int width, int height)
{
    std::vector<Label> labels;
    if (!scene.grid)
        return labels;
    const std::vector<SpherePlacement> spheres = layout_grid(scene, width, height);
    const glm::dvec2 band = label_bands(width, height);
    for (const SpherePlacement& s : spheres) {
        const double top = height - s.center_px.y; // from the top
        if (s.row == 0) {
            char text[48];
            std::snprintf(text, sizeof text, "sigma = %.2f rad", scene.sigmas[s.column]);
            labels.push_back({text, s.center_px.x, 0.5 * band.y, true});
        }
        if (s.column == 0) {
            std::string name = scene.rows[s.row].name();
            if (scene.shows_difference(s.row))
                name = "|" + name + " - " + scene.difference_reference.name() + "|";
            labels.push_back({name, std::min(scene.left_inset_px, 0.6 * width) + 6.0, top, false});
        }
    }
    return labels;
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
