// The BRDF plot window: pi Lr/(rho E0) in the plane of incidence, from the double reference.
#include "ui/brdf_plot.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "base/format.h"
#include "brdf/models.h"
#include "brdf/plot_data.h"
#include "brdf/roughness_units.h"

namespace onlab::ui {

namespace {

const int kSamples = int(plot_angles_deg().size()); // theta_r from -89 to 89 deg

// The rows' models, each once, in the order they first appear; not a user model (file:PATH),
// whose code has no C++ path for the plot's CPU curves.
std::vector<Model> distinct_models(const GridScene& scene)
{
    std::vector<Model> models;
    for (const Model& m : scene.rows)
        if (!m.is_user() && std::find(models.begin(), models.end(), m) == models.end())
            models.push_back(m);
    return models;
}

// pi Lr/(rho E0) of a facing normal against theta_r (rho = 1): the samples `onlab plot` draws
// (brdf/plot_data.h); negative theta_r is the far side (phi = 180).
std::vector<double> curve(const Model& m, double theta_i_deg, double sigma)
{
    std::vector<double> c;
    for (const PlotSample& s : plot_curve(m, sigma, 1.0, PlotAxis::theta_r, theta_i_deg).samples)
        c.push_back(s.value);
    return c;
}

// The theta_r = 0 line and the axis figures, over the curves.
void axes(ImDrawList* draw, const ImVec2& origin, const ImVec2& size, double top)
{
    const float zero = origin.x + size.x * 0.5f;
    draw->AddLine(ImVec2(zero, origin.y), ImVec2(zero, origin.y + size.y),
                  IM_COL32(90, 90, 90, 255));
    const std::string top_text = format_text("%.2f", top);
    const ImU32 grey = IM_COL32(160, 160, 160, 255);
    draw->AddText(ImVec2(origin.x + size.x - 40, origin.y + 4), grey, top_text.c_str());
    draw->AddText(ImVec2(origin.x + 4, origin.y + size.y - 16), grey, "-90");
    draw->AddText(ImVec2(origin.x + size.x - 24, origin.y + size.y - 16), grey, "90");
}

} // namespace

void brdf_plot(const GridScene& scene, Controls& controls)
{
    float& sigma = controls.plot_sigma;
    ImGui::SetNextWindowSize(ImVec2(380, 300), ImGuiCond_FirstUseEver);
    // Under the panel, or under its title bar when both start collapsed.
    ImGui::SetNextWindowPos(ImVec2(10, controls.start_collapsed ? 36 : 440),
                            ImGuiCond_FirstUseEver);
    begin_panel_width(controls.start_collapsed, controls.plot_collapsed);
    ImGui::SetNextWindowBgAlpha(0.8f);
    const bool open = ImGui::Begin("BRDF plot###plot");
    controls.plot_collapsed = ImGui::IsWindowCollapsed();
    if (!open) {
        ImGui::End();
        return;
    }
    if (scene.roughness_unit == RoughnessUnit::r) { // the slider in r, the curve at its sigma
        float r = float(fon_r_of_sigma(sigma));
        if (ImGui::SliderFloat("r (0..1)", &r, 0.0f, 0.89f, "%.2f"))
            sigma = float(sigma_of_fon_r(std::clamp(double(r), 0.0, 0.89)));
    } else {
        ImGui::SliderFloat("sigma (rad)", &sigma, 0.0f, 1.5708f, "%.2f");
    }
    ImGui::TextWrapped("pi Lr/(rho E0) against theta_r in the plane of incidence (theta_i = %.0f "
                       "deg; negative theta_r: the far side, phi = 180 deg)",
                       scene.light_theta_deg);
    if (std::any_of(scene.rows.begin(), scene.rows.end(),
                    [](const Model& m) { return m.is_user(); }))
        ImGui::TextDisabled("file: rows are not plotted (the plot is the C++ reference's)");
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 size(std::max(100.0f, ImGui::GetContentRegionAvail().x),
                      std::max(80.0f, ImGui::GetContentRegionAvail().y - 4));
    ImGui::InvisibleButton("plot", size);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRect(origin, ImVec2(origin.x + size.x, origin.y + size.y),
                  IM_COL32(120, 120, 120, 255));
    const std::vector<Model> models = distinct_models(scene);
    std::vector<std::vector<double>> curves;
    double top = 0.2; // the least scale, so that curves near black are not blown up to fill it
    for (const Model& m : models) {
        curves.push_back(curve(m, scene.light_theta_deg, double(sigma)));
        top = std::max(top, *std::max_element(curves.back().begin(), curves.back().end()));
    }
    top *= 1.1; // headroom over the highest curve
    const ImU32 palette[] = {IM_COL32(230, 230, 230, 255), IM_COL32(255, 140, 40, 255),
                             IM_COL32(80, 170, 255, 255),  IM_COL32(120, 220, 100, 255),
                             IM_COL32(240, 90, 160, 255),  IM_COL32(250, 220, 60, 255)};
    for (size_t m = 0; m < curves.size(); ++m) {
        std::vector<ImVec2> pts;
        for (int k = 0; k < kSamples; ++k)
            pts.push_back(ImVec2(origin.x + size.x * k / (kSamples - 1),
                                 origin.y + size.y * float(1 - curves[m][k] / top)));
        const ImU32 c = palette[m % 6];
        draw->AddPolyline(pts.data(), int(pts.size()), c, 0, 2.0f);
        draw->AddText(ImVec2(origin.x + 6, origin.y + 4 + 14 * float(m)), c,
                      models[m].name().c_str());
    }
    axes(draw, origin, size, top);
    ImGui::End();
}

} // namespace onlab::ui
