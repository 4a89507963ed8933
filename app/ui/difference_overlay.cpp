// The overlay over the grid: labels, the difference rows' colour bars and their figures.
#include "ui/difference_overlay.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/stats.h"
#include "brdf/angle_grid.h"
#include "brdf/models.h"
#include "brdf/error_units.h"
#include "ui/heat.h"

namespace onlab::ui {

DifferenceStats difference_stats(const GridScene& scene, int row)
{
    const glm::dvec3 light = grid_light_direction(scene), view(0, 0, 1);
    const double rho = scene.rho.y;
    const std::vector<glm::dvec3> normals = disc_normals(40);
    ErrorAccumulator e;
    for (double sigma : scene.sigmas)
        for (const glm::dvec3& normal : normals) {
            const double a = evaluate(scene.rows[row], normal, light, view, sigma, rho);
            const double b = evaluate(scene.difference_reference, normal, light, view, sigma, rho);
            e.add(error_units(a, b, rho));
        }
    return {e.max, e.rms()};
}

const DifferenceStats& DifferenceCache::get(const GridScene& scene, int row)
{
    std::vector<double> now = scene.sigmas;
    const glm::dvec3 l = grid_light_direction(scene);
    now.insert(now.end(), {l.x, l.y, l.z, scene.rho.y, double(scene.difference_reference.id),
                           double(scene.difference_reference.lut)});
    for (const Model& m : scene.rows)
        now.insert(now.end(), {double(m.id), double(m.lut)});
    if (now != key_) {
        key_ = now;
        stats_.clear();
    }
    auto it = stats_.find(row);
    if (it == stats_.end())
        it = stats_.emplace(row, difference_stats(scene, row)).first;
    return it->second;
}

namespace {

// ImGui takes sRGB-encoded colours; the heat map is defined in linear RGB like the shader's.
ImU32 colour(const glm::vec3& linear)
{
    const auto enc = [](float c) {
        c = std::clamp(c, 0.0f, 1.0f);
        return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    };
    return ImGui::ColorConvertFloat4ToU32(ImVec4(enc(linear.x), enc(linear.y), enc(linear.z), 1));
}

void labels(ImDrawList* draw, const GridScene& scene, const Frame& frame)
{
    for (const Label& label : grid_labels(scene, frame)) {
        const ImVec2 size = ImGui::CalcTextSize(label.text.c_str());
        const float x = float(label.centred ? label.x - size.x / 2 : label.x);
        draw->AddText(ImVec2(x, float(label.y) - size.y / 2), IM_COL32(235, 235, 235, 255),
                      label.text.c_str());
    }
}

// The heat map's colour bar from 0 to the scene's scale at (x0, y0), the row's figures under it.
void colour_bar(ImDrawList* draw, float x0, float y0, double scale, const DifferenceStats& stats)
{
    const float w = 110, h = 8;
    for (int i = 0; i < 22; ++i)
        draw->AddRectFilled(ImVec2(x0 + w * i / 22, y0), ImVec2(x0 + w * (i + 1) / 22, y0 + h),
                            colour(heat(i / 21.0f)));
    char text[96];
    std::snprintf(text, sizeof text, "0 .. %.3g\nmax %.3g, RMS %.3g", scale, stats.max, stats.rms);
    draw->AddText(ImVec2(x0, y0 + h + 2), IM_COL32(235, 235, 235, 255), text);
}

} // namespace

void overlay(const GridScene& scene, const Frame& frame, DifferenceCache& cache)
{
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    labels(draw, scene, frame);
    const std::vector<SpherePlacement> spheres = layout_grid(scene, frame);
    for (int row : scene.difference_rows) {
        if (row >= int(scene.rows.size()))
            continue;
        double top = 0;
        for (const SpherePlacement& s : spheres)
            if (s.row == row)
                top = frame.height - s.center_px.y + 10; // under the row's label
        const float x0 = float(std::min(frame.left_inset_px, 0.6 * frame.width)) + 6;
        colour_bar(draw, x0, float(top), scene.difference_scale, cache.get(scene, row));
    }
}

} // namespace onlab::ui
