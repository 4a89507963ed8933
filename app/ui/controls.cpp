// The control panel and the help window, in Dear ImGui: every edit goes straight into the scene or
// the controls; what the run loop must carry out comes back as Requests.
#include "ui/controls.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "base/errors.h"
#include "base/numbers.h"
#include "brdf/models.h"
#include "scene/label_layout.h"
#include "scene/scene_file.h"
#include "ui/demo.h"
#include "user/user_shader.h"

namespace onlab::ui {

Controls controls_for(const GridScene& scene)
{
    Controls c;
    c.sigma_lo = float(in_unit(scene.sigmas.front(), scene.roughness_unit));
    c.sigma_hi = float(in_unit(scene.sigmas.back(), scene.roughness_unit));
    c.columns = int(scene.sigmas.size());
    c.lut = std::any_of(scene.rows.begin(), scene.rows.end(), [](auto& m) { return m.lut; });
    for (const Model& m : scene.rows)
        if (m.is_user() &&
            std::find(c.user_models.begin(), c.user_models.end(), m) == c.user_models.end())
            c.user_models.push_back(m);
    return c;
}

Requests& Requests::operator|=(const Requests& other)
{
    vsync_changed |= other.vsync_changed;
    screenshot |= other.screenshot;
    quit |= other.quit;
    if (!other.preset_error.empty())
        preset_error = other.preset_error;
    return *this;
}

Requests load_preset(GridScene& scene, const char* name)
{
    Requests r;
    try {
        GridScene loaded = load_scene(default_scenes_dir() / (std::string(name) + ".json"));
        loaded.labels = scene.labels;
        loaded.roughness_unit = scene.roughness_unit; // the axis the user chose stays
        scene = loaded;
    } catch (const UsageError& e) {
        r.preset_error = e.what();
    }
    return r;
}

void apply_lut_switch(GridScene& scene, bool lut)
{
    for (Model& m : scene.rows)
        m.lut = m.has_lut_mode() && lut;
}

namespace {

std::vector<double> even_sigmas(double lo, double hi, int n)
{
    std::vector<double> v;
    for (int i = 0; i < n; ++i)
        v.push_back(n == 1 ? lo : lo + (hi - lo) * i / (n - 1));
    return v;
}

// The index of `model` in `all`; 0 if it is not there.
int model_index(const Model& model, const std::vector<Model>& all = all_models())
{
    int current = 0;
    for (size_t k = 0; k < all.size(); ++k)
        if (all[k] == model)
            current = int(k);
    return current;
}

// Frame time, the models in use, the presets and the help switch.
Requests panel_header(GridScene& scene, Controls& c, double frame_ms)
{
    ImGui::Text("%.2f ms/frame (%.0f fps)", frame_ms, 1000.0 / std::max(frame_ms, 1e-3));
    std::string mix;
    for (const Model& m : scene.rows)
        mix += (mix.empty() ? "" : ", ") + m.name();
    ImGui::TextWrapped("models: %s", mix.c_str());
    Requests r;
    if (ImGui::Button("default"))
        r |= load_preset(scene, "default");
    ImGui::SameLine();
    if (ImGui::Button("moon"))
        r |= load_preset(scene, "moon");
    ImGui::SameLine();
    if (ImGui::Button("grazing"))
        r |= load_preset(scene, "grazing");
    ImGui::SameLine();
    if (ImGui::Button("help"))
        c.help = !c.help;
    return r;
}

// One row: its model, its difference switch and its remove button. False once the row is removed
// (the rows after it have moved up, so the caller stops for this frame). `all`: onlab's models,
// then the user's.
bool row_controls(GridScene& scene, size_t r, const std::vector<Model>& all)
{
    int current = model_index(scene.rows[r], all);
    ImGui::SetNextItemWidth(170);
    if (ImGui::Combo(
            "##model", &current,
            [](void* data, int i, const char** out) {
                static std::string name;
                name = static_cast<const std::vector<Model>*>(data)->at(i).name();
                *out = name.c_str();
                return true;
            },
            const_cast<std::vector<Model>*>(&all), int(all.size())))
        scene.rows[r] = all[current], scene.cell_models.clear(); // an edit ends the budget's choice
    ImGui::SameLine();
    bool diff = scene.shows_difference(int(r));
    // A user model's program holds no onlab BRDF code, so no reference beside it: no difference
    // view for its row (render/renderer.h).
    const bool user = scene.rows[r].is_user();
    if (user)
        ImGui::BeginDisabled();
    const bool toggled = ImGui::Checkbox("difference", &diff);
    if (user) {
        ImGui::EndDisabled();
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip("a user model has no difference view (its program holds no onlab "
                              "BRDF code): compare it with onlab compare --backend gl");
    }
    if (toggled && !user) {
        auto& d = scene.difference_rows;
        if (diff)
            d.push_back(int(r));
        else
            d.erase(std::remove(d.begin(), d.end(), int(r)), d.end());
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("x") && scene.rows.size() > 1) {
        scene.rows.erase(scene.rows.begin() + long(r));
        scene.difference_rows.clear();
        scene.cell_models.clear();
        return false;
    }
    return true;
}

void rows_section(GridScene& scene, const Controls& c)
{
    if (!ImGui::CollapsingHeader("rows", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    std::vector<Model> all = all_models();
    all.insert(all.end(), c.user_models.begin(), c.user_models.end());
    for (size_t r = 0; r < scene.rows.size(); ++r) {
        ImGui::PushID(int(r));
        const bool kept = row_controls(scene, r, all);
        ImGui::PopID();
        if (!kept)
            break;
    }
    if (ImGui::Button("add row") && scene.rows.size() < 10) {
        scene.rows.push_back(parse_model("on-full"));
        scene.cell_models.clear();
    }
}

void roughness_section(GridScene& scene, Controls& c)
{
    if (!ImGui::CollapsingHeader("roughness and albedo", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    // The axis in sigma (radians, the paper's) or in r (OpenPBR's, MaterialX's and Blender's
    // roughness, docs/roughness.md): the same columns, their range shown and edited in the unit.
    bool in_r = scene.roughness_unit == RoughnessUnit::r;
    if (ImGui::Checkbox("roughness as r (OpenPBR, Blender)", &in_r)) {
        scene.roughness_unit = in_r ? RoughnessUnit::r : RoughnessUnit::sigma_rad;
        c.sigma_lo = float(in_unit(scene.sigmas.front(), scene.roughness_unit));
        c.sigma_hi = float(in_unit(scene.sigmas.back(), scene.roughness_unit));
    }
    const float top = in_r ? float(max_mapped_r()) - 1e-3f : 3.0f;
    bool changed =
        ImGui::DragFloatRange2(in_r ? "r (0..1)" : "sigma (rad)", &c.sigma_lo, &c.sigma_hi,
                               in_r ? 0.005f : 0.01f, 0.0f, top, "%.2f", "%.2f");
    changed |= ImGui::SliderInt("columns", &c.columns, 1, 12);
    if (changed) {
        c.sigma_lo = std::clamp(c.sigma_lo, 0.0f, top);
        c.sigma_hi = std::clamp(c.sigma_hi, c.sigma_lo, top);
        scene.sigmas = even_sigmas(c.sigma_lo, c.sigma_hi, c.columns);
        if (in_r) // evenly spaced in r, each column drawn at its sigma
            for (double& v : scene.sigmas)
                v = sigma_of_fon_r(v);
        scene.cell_models.clear(); // the error budget chose per sigma: an edit ends its choice
    }
    float rho[3] = {float(scene.rho.x), float(scene.rho.y), float(scene.rho.z)};
    if (ImGui::ColorEdit3("albedo (linear)", rho, ImGuiColorEditFlags_Float))
        scene.rho = glm::dvec3(rho[0], rho[1], rho[2]);
}

// A disc that shows the light's direction seen from the camera; click or drag to move it.
void light_disc(GridScene& scene)
{
    const float r = 48;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 centre(origin.x + r, origin.y + r);
    ImGui::InvisibleButton("light disc", ImVec2(2 * r, 2 * r));
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddCircleFilled(centre, r, IM_COL32(40, 40, 48, 255));
    draw->AddCircle(centre, r, IM_COL32(140, 140, 140, 255));
    const double t = scene.light_theta_deg * kPi / 180, p = scene.light_phi_deg * kPi / 180;
    const float lx = float(std::sin(t) * std::cos(p)), ly = float(std::sin(t) * std::sin(p));
    draw->AddCircleFilled(ImVec2(centre.x + r * lx, centre.y - r * ly), 5,
                          std::cos(t) >= 0 ? IM_COL32(255, 220, 80, 255)
                                           : IM_COL32(120, 100, 40, 255));
    if (ImGui::IsItemActive()) {
        const ImVec2 m = ImGui::GetIO().MousePos;
        const double x = (m.x - centre.x) / r, y = -(m.y - centre.y) / r;
        const double len = std::min(1.0, std::sqrt(x * x + y * y));
        scene.light_theta_deg = std::asin(len) * 180 / kPi;
        scene.light_phi_deg = std::atan2(y, x) * 180 / kPi;
    }
}

void light_section(GridScene& scene)
{
    if (!ImGui::CollapsingHeader("light and camera", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    light_disc(scene);
    ImGui::SameLine();
    ImGui::BeginGroup();
    float theta = float(scene.light_theta_deg), phi = float(scene.light_phi_deg);
    if (ImGui::SliderFloat("theta", &theta, 0, 180, "%.1f deg"))
        scene.light_theta_deg = theta;
    if (ImGui::SliderFloat("phi", &phi, -180, 180, "%.1f deg"))
        scene.light_phi_deg = phi;
    ImGui::Text("camera yaw %.0f, pitch %.0f", scene.camera_yaw_deg, scene.camera_pitch_deg);
    if (ImGui::SmallButton("reset camera"))
        scene.camera_yaw_deg = scene.camera_pitch_deg = 0;
    ImGui::EndGroup();
}

void lut_section(GridScene& scene, Controls& c)
{
    if (!ImGui::CollapsingHeader("lookup table", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    if (ImGui::Checkbox("LUT switch: the simplified and full rows read their factors from textures",
                        &c.lut))
        apply_lut_switch(scene, c.lut);
    int size_index = int(std::log2(scene.lut_size)) - 6;
    const char* sizes[] = {"64", "128", "256", "512", "1024"};
    if (ImGui::Combo("sin*tan LUT size", &size_index, sizes, 5)) // the full rows: 256^2 always
        scene.lut_size = 64 << size_index;
}

void difference_section(GridScene& scene)
{
    if (!ImGui::CollapsingHeader("difference view"))
        return;
    const std::vector<Model>& all = all_models();
    const int current = model_index(scene.difference_reference);
    std::vector<std::string> names;
    for (const Model& m : all)
        names.push_back(m.name());
    if (ImGui::BeginCombo("reference", names[current].c_str())) {
        for (size_t k = 0; k < all.size(); ++k)
            if (ImGui::Selectable(names[k].c_str(), int(k) == current))
                scene.difference_reference = all[k];
        ImGui::EndCombo();
    }
    float scale = float(scene.difference_scale);
    if (ImGui::SliderFloat("heat map top", &scale, 1e-4f, 1.0f, "%.4f",
                           ImGuiSliderFlags_Logarithmic))
        scene.difference_scale = scale;
}

// vsync and screenshot; then the platform, and the errors that are still standing.
Requests panel_footer(Controls& c, const PanelStatus& status, const std::string& preset_error)
{
    Requests r;
    r.vsync_changed = ImGui::Checkbox("vsync", &c.vsync);
    ImGui::SameLine();
    r.screenshot = ImGui::Button("screenshot");
    ImGui::TextDisabled("%s", status.description.c_str());
    if (!preset_error.empty())
        ImGui::TextWrapped("preset: %s", preset_error.c_str());
    if (!status.shader_error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 90, 90, 255));
        ImGui::TextWrapped("shader error (the last good program stays in use):\n%s",
                           status.shader_error.c_str());
        ImGui::PopStyleColor();
    }
    return r;
}

} // namespace

void user_params_section(GridScene& scene, const std::vector<UserShader>& shaders)
{
    std::vector<const UserParam*> params; // each name once: a name sets every model declaring it
    for (const UserShader& u : shaders)
        for (const UserParam& p : u.params)
            if (std::none_of(params.begin(), params.end(),
                             [&](const UserParam* q) { return q->name == p.name; }))
                params.push_back(&p);
    if (params.empty() || !ImGui::CollapsingHeader("parameters", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    for (const UserParam* p : params) {
        const auto given = scene.user_params.find(p->name);
        float value = float(given == scene.user_params.end() ? p->value : given->second);
        // The range of the annotation, @param(MIN, MAX, DEFAULT), of the first file declaring it.
        if (ImGui::SliderFloat(p->name.c_str(), &value, float(p->min), float(p->max), "%.4g"))
            scene.user_params[p->name] = std::clamp(double(value), p->min, p->max);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s:%d: @param(%g, %g), default %g", p->file.c_str(), p->line, p->min,
                              p->max, p->value);
    }
}

void begin_panel_width(bool start_collapsed, bool collapsed)
{
    if (start_collapsed)
        ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    const float w = float(collapsed ? kCollapsedPanelWidthPx : kPanelWidthPx);
    ImGui::SetNextWindowSizeConstraints(ImVec2(w, 0), ImVec2(w, 1e6f));
}

Requests control_panel(GridScene& scene, Controls& controls, const PanelStatus& status)
{
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(float(kPanelWidthPx), 420), ImGuiCond_FirstUseEver);
    begin_panel_width(controls.start_collapsed, controls.panel_collapsed);
    ImGui::SetNextWindowBgAlpha(0.8f);
    // The same window (###controls) under a shorter title when collapsed to a narrow bar.
    const bool open = ImGui::Begin(
        controls.panel_collapsed ? "onlab###controls" : "onlab (U hides, H helps)###controls");
    controls.panel_collapsed = ImGui::IsWindowCollapsed();
    if (!open) {
        ImGui::End();
        return {};
    }
    Requests r = panel_header(scene, controls, status.frame_ms);
    rows_section(scene, controls);
    if (status.user_shaders)
        user_params_section(scene, *status.user_shaders);
    roughness_section(scene, controls);
    light_section(scene);
    lut_section(scene, controls);
    difference_section(scene);
    // A preset that failed in this frame is shown in this frame.
    r |= panel_footer(controls, status,
                      r.preset_error.empty() ? status.preset_error : r.preset_error);
    ImGui::End();
    return r;
}

void help_window(bool& open)
{
    ImGui::SetNextWindowPos(ImVec2(380, 10), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("help (H)", &open, ImGuiWindowFlags_AlwaysAutoResize))
        ImGui::TextUnformatted(window_shortcuts());
    ImGui::End();
}

} // namespace onlab::ui
