// The overlay over the grid: the fitted labels, the difference rows' colour bars and figures.
#include "ui/difference_overlay.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "render/heat.h"

namespace onlab::ui {

const DifferenceStats& DifferenceCache::get(const GridScene& scene, int row)
{
    std::vector<double> now = scene.sigmas;
    const glm::dvec3 l = grid_light_direction(scene);
    now.insert(now.end(), {l.x, l.y, l.z, scene.rho.y, double(scene.difference_reference.id),
                           double(scene.difference_reference.lut)});
    for (const Model& m : scene.rows)
        now.insert(now.end(), {double(m.id), double(m.lut)});
    for (const auto& [cell, choice] : scene.cell_models) // the error budget's, which the row draws
        now.insert(now.end(), {double(cell.row), double(cell.column), double(choice.model.id),
                               double(choice.model.lut)});
    if (now != key_) {
        key_ = now;
        stats_.clear();
    }
    auto it = stats_.find(row);
    if (it == stats_.end())
        it = stats_.emplace(row, difference_stats(scene, row)).first;
    return it->second;
}

LabelFont window_label_font()
{
    const MeasureText measure = [](const std::string& text, int) {
        const ImVec2 size = ImGui::CalcTextSize(text.c_str());
        return TextExtent{size.x, size.y};
    };
    const int size = int(ImGui::GetFontSize());
    return {measure, size, size};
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

ImVec2 at(double x, double y) { return ImVec2(float(x), float(y)); }

// The bar a pixel column at a time, as `render` draws it; past its top, a triangle if saturated.
void colour_bar(ImDrawList* draw, const ColourBar& c)
{
    const int x0 = int(std::lround(c.bar.x0)), x1 = int(std::lround(c.bar.x1));
    for (int x = x0; x < x1; ++x)
        draw->AddRectFilled(at(x, c.bar.y0), at(x + 1, c.bar.y1),
                            colour(heat(float((x - x0 + 0.5) / (x1 - x0)))));
    if (c.saturated)
        draw->AddTriangleFilled(at(c.beyond.x0, c.beyond.y0),
                                at(c.beyond.x1, 0.5 * (c.beyond.y0 + c.beyond.y1)),
                                at(c.beyond.x0, c.beyond.y1), colour(heat(1.0f)));
}

} // namespace

void overlay(const GridScene& scene, const Frame& frame, DifferenceCache& cache)
{
    const FittedLabels fitted = fit_labels(scene, frame, window_label_font(),
                                           [&](int row) { return cache.get(scene, row); });
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    for (const ColourBar& c : fitted.bars)
        colour_bar(draw, c);
    for (const FittedLabel& l : fitted.labels) {
        if (l.backdrop)
            draw->AddRectFilled(at(l.box.x0 - 2, l.box.y0 - 2), at(l.box.x1 + 2, l.box.y1 + 2),
                                IM_COL32(0, 0, 0, 200));
        draw->AddText(at(l.box.x0, l.box.y0), IM_COL32(235, 235, 235, 255), l.text.c_str());
    }
}

} // namespace onlab::ui
