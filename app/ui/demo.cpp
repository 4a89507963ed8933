// The windowed demo: controls, labels, difference view, BRDF plot, hot reload, screenshots.
#include "ui/demo.h"

#include "gl/gl.h"
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "brdf/probes.h"
#include "base/stats.h"
#include "brdf/angle_grid.h"
#include "brdf/models.h"
#include "base/errors.h"
#include "base/files.h"
#include "scene/layout.h"
#include "scene/scene_file.h"
#include "platform/window.h"
#include "render/image_io.h"
#include "render/renderer.h"
#include "render/report.h"
#include "ui/heat.h"

namespace fs = std::filesystem;

namespace onlab {

const char* window_shortcuts()
{
    return "  H, F1      show or hide the help\n"
           "  U          show or hide the controls (the grid alone, as `render` draws it)\n"
           "  1, 2, 3    presets: default comparison, the rough full moon, grazing light\n"
           "  L          the LUT switch: the simplified rows take sin*tan from the texture\n"
           "  D          difference view of every row against the reference, on or off\n"
           "  V          vsync on or off\n"
           "  S, F12     screenshot: a PNG like `onlab render` writes (onlab-window-N.png)\n"
           "  arrows     move the light (left/right: phi, up/down: theta)\n"
           "  R          reset the camera\n"
           "  Esc        quit\n"
           "  mouse      left-drag: orbit the camera; right-drag: move the light\n";
}

namespace {

// Modification times of every file under the glsl directory, for hot reload.
class GlslWatch {
  public:
    explicit GlslWatch(fs::path root) : root_(std::move(root)) { changed(); }
    bool changed()
    {
        std::map<std::string, fs::file_time_type> now;
        std::error_code ec;
        for (auto it = fs::recursive_directory_iterator(root_, ec);
             !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
            if (it->is_regular_file(ec))
                now[it->path().string()] = it->last_write_time(ec);
        const bool differ = now != times_;
        times_ = std::move(now);
        return differ;
    }

  private:
    fs::path root_;
    std::map<std::string, fs::file_time_type> times_;
};

// The presets are the scene files scenes/default.json, moon.json (the chapter's opening example:
// light behind the viewer, Lambert beside a rough sphere) and grazing.json (light at 80 deg).
// A preset that does not load leaves the scene as it was and says why.
void load_preset(GridScene& s, const char* name, std::string& error)
{
    try {
        GridScene loaded = load_scene(default_scenes_dir() / (std::string(name) + ".json"));
        loaded.labels = s.labels;
        s = loaded;
    } catch (const UsageError& e) {
        error = e.what();
    }
}

std::vector<double> even_sigmas(double lo, double hi, int n)
{
    std::vector<double> v;
    for (int i = 0; i < n; ++i)
        v.push_back(n == 1 ? lo : lo + (hi - lo) * i / (n - 1));
    return v;
}

// The model a row shows once the LUT switch is applied.
Model with_lut(Model m, bool lut)
{
    m.lut = m.has_lut_mode() && lut;
    return m;
}

struct DifferenceStats {
    double max = 0, rms = 0;
};

// |row model - reference| in pi Lr/(rho E0) over the visible disc of every sphere of the row,
// on the double reference: the figures under the heat map.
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

ImU32 colour(const glm::vec3& linear)
{
    const auto enc = [](float c) {
        c = std::clamp(c, 0.0f, 1.0f);
        return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    };
    return ImGui::ColorConvertFloat4ToU32(ImVec4(enc(linear.x), enc(linear.y), enc(linear.z), 1));
}

// The paper's classic figure: radiance against view angle in the plane of incidence.
void brdf_plot(const GridScene& scene, float& sigma)
{
    ImGui::SetNextWindowSize(ImVec2(380, 300), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowPos(ImVec2(10, 440), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.8f);
    if (!ImGui::Begin("BRDF plot")) {
        ImGui::End();
        return;
    }
    ImGui::SliderFloat("sigma (rad)", &sigma, 0.0f, 1.5708f, "%.2f");
    ImGui::TextWrapped("pi Lr/(rho E0) against theta_r in the plane of incidence (theta_i = %.0f "
                       "deg; negative theta_r: the far side, phi = 180 deg)",
                       scene.light_theta_deg);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 size(std::max(100.0f, ImGui::GetContentRegionAvail().x),
                      std::max(80.0f, ImGui::GetContentRegionAvail().y - 4));
    ImGui::InvisibleButton("plot", size);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRect(origin, ImVec2(origin.x + size.x, origin.y + size.y),
                  IM_COL32(120, 120, 120, 255));
    const double ti = scene.light_theta_deg * M_PI / 180;
    std::vector<Model> models;
    for (const Model& m : scene.rows)
        if (std::find(models.begin(), models.end(), m) == models.end())
            models.push_back(m);
    std::vector<std::vector<double>> curves;
    double top = 0.2;
    const int samples = 179;
    for (const Model& m : models) {
        std::vector<double> c;
        for (int k = 0; k < samples; ++k) {
            const double tr = (-89.0 + k) * M_PI / 180;
            const glm::dvec3 v(std::sin(tr), 0, std::cos(tr));
            c.push_back(M_PI * evaluate(m, glm::dvec3(0, 0, 1), light_direction(ti), v,
                                        double(sigma), 1.0));
            top = std::max(top, c.back());
        }
        curves.push_back(c);
    }
    const ImU32 palette[] = {IM_COL32(230, 230, 230, 255), IM_COL32(255, 140, 40, 255),
                             IM_COL32(80, 170, 255, 255),  IM_COL32(120, 220, 100, 255),
                             IM_COL32(240, 90, 160, 255),  IM_COL32(250, 220, 60, 255)};
    for (size_t m = 0; m < curves.size(); ++m) {
        std::vector<ImVec2> pts;
        for (int k = 0; k < samples; ++k)
            pts.push_back(ImVec2(origin.x + size.x * k / (samples - 1),
                                 origin.y + size.y * float(1 - curves[m][k] / (1.1 * top))));
        const ImU32 c = palette[m % 6];
        draw->AddPolyline(pts.data(), int(pts.size()), c, 0, 2.0f);
        draw->AddText(ImVec2(origin.x + 6, origin.y + 4 + 14 * float(m)), c,
                      models[m].name().c_str());
    }
    const float zero = origin.x + size.x * 0.5f;
    draw->AddLine(ImVec2(zero, origin.y), ImVec2(zero, origin.y + size.y),
                  IM_COL32(90, 90, 90, 255));
    char top_text[32];
    std::snprintf(top_text, sizeof top_text, "%.2f", 1.1 * top);
    draw->AddText(ImVec2(origin.x + size.x - 40, origin.y + 4), IM_COL32(160, 160, 160, 255),
                  top_text);
    draw->AddText(ImVec2(origin.x + 4, origin.y + size.y - 16), IM_COL32(160, 160, 160, 255),
                  "-90");
    draw->AddText(ImVec2(origin.x + size.x - 24, origin.y + size.y - 16),
                  IM_COL32(160, 160, 160, 255), "90");
    ImGui::End();
}

// A disc that shows the light's direction seen from the camera; click or drag to move it.
bool light_disc(GridScene& scene)
{
    const float r = 48;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 centre(origin.x + r, origin.y + r);
    ImGui::InvisibleButton("light disc", ImVec2(2 * r, 2 * r));
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddCircleFilled(centre, r, IM_COL32(40, 40, 48, 255));
    draw->AddCircle(centre, r, IM_COL32(140, 140, 140, 255));
    const double t = scene.light_theta_deg * M_PI / 180, p = scene.light_phi_deg * M_PI / 180;
    const float lx = float(std::sin(t) * std::cos(p)), ly = float(std::sin(t) * std::sin(p));
    draw->AddCircleFilled(ImVec2(centre.x + r * lx, centre.y - r * ly), 5,
                          std::cos(t) >= 0 ? IM_COL32(255, 220, 80, 255)
                                           : IM_COL32(120, 100, 40, 255));
    if (ImGui::IsItemActive()) {
        const ImVec2 m = ImGui::GetIO().MousePos;
        const double x = (m.x - centre.x) / r, y = -(m.y - centre.y) / r;
        const double len = std::min(1.0, std::sqrt(x * x + y * y));
        scene.light_theta_deg = std::asin(len) * 180 / M_PI;
        scene.light_phi_deg = std::atan2(y, x) * 180 / M_PI;
        return true;
    }
    return false;
}

struct Controls {
    float sigma_lo = 0, sigma_hi = 1;
    int columns = 6;
    bool lut = true;
    bool vsync = true;
    bool help = false;
    bool hidden = false; // U: the grid alone
    float plot_sigma = 0.5f;
};

void control_panel(GridScene& scene, Controls& c, const std::string& shader_error, double frame_ms,
                   const std::string& description, bool& vsync_changed, bool& screenshot,
                   std::string& preset_error)
{
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, 420), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.8f);
    ImGui::Begin("onlab (U hides, H helps)");
    ImGui::Text("%.2f ms/frame (%.0f fps)", frame_ms, 1000.0 / std::max(frame_ms, 1e-3));
    std::string mix;
    for (const Model& m : scene.rows)
        mix += (mix.empty() ? "" : ", ") + m.name();
    ImGui::TextWrapped("models: %s", mix.c_str());
    if (ImGui::Button("default"))
        load_preset(scene, "default", preset_error);
    ImGui::SameLine();
    if (ImGui::Button("moon"))
        load_preset(scene, "moon", preset_error);
    ImGui::SameLine();
    if (ImGui::Button("grazing"))
        load_preset(scene, "grazing", preset_error);
    ImGui::SameLine();
    if (ImGui::Button("help"))
        c.help = !c.help;

    if (ImGui::CollapsingHeader("rows", ImGuiTreeNodeFlags_DefaultOpen)) {
        const std::vector<Model>& all = all_models();
        for (size_t r = 0; r < scene.rows.size(); ++r) {
            ImGui::PushID(int(r));
            int current = 0;
            for (size_t k = 0; k < all.size(); ++k)
                if (all[k] == scene.rows[r])
                    current = int(k);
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
                scene.rows[r] = all[current],
                scene.cell_models.clear(); // an edit ends the budget's choice
            ImGui::SameLine();
            bool diff = scene.shows_difference(int(r));
            if (ImGui::Checkbox("difference", &diff)) {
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
                ImGui::PopID();
                break;
            }
            ImGui::PopID();
        }
        if (ImGui::Button("add row") && scene.rows.size() < 10) {
            scene.rows.push_back(parse_model("on-full"));
            scene.cell_models.clear();
        }
    }
    if (ImGui::CollapsingHeader("roughness and albedo", ImGuiTreeNodeFlags_DefaultOpen)) {
        bool changed = ImGui::DragFloatRange2("sigma (rad)", &c.sigma_lo, &c.sigma_hi, 0.01f, 0.0f,
                                              3.0f, "%.2f", "%.2f");
        changed |= ImGui::SliderInt("columns", &c.columns, 1, 12);
        if (changed) {
            scene.sigmas = even_sigmas(c.sigma_lo, c.sigma_hi, c.columns);
            scene.cell_models.clear(); // the error budget chose per sigma: an edit ends its choice
        }
        float rho[3] = {float(scene.rho.x), float(scene.rho.y), float(scene.rho.z)};
        if (ImGui::ColorEdit3("albedo (linear)", rho, ImGuiColorEditFlags_Float))
            scene.rho = glm::dvec3(rho[0], rho[1], rho[2]);
    }
    if (ImGui::CollapsingHeader("light and camera", ImGuiTreeNodeFlags_DefaultOpen)) {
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
    if (ImGui::CollapsingHeader("lookup table", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (ImGui::Checkbox("LUT switch: the simplified rows read sin*tan from the texture",
                            &c.lut))
            for (Model& m : scene.rows)
                m = with_lut(m, c.lut);
        int size_index = int(std::log2(scene.lut_size)) - 6;
        const char* sizes[] = {"64", "128", "256", "512", "1024"};
        if (ImGui::Combo("LUT size", &size_index, sizes, 5))
            scene.lut_size = 64 << size_index;
    }
    if (ImGui::CollapsingHeader("difference view")) {
        const std::vector<Model>& all = all_models();
        int current = 0;
        for (size_t k = 0; k < all.size(); ++k)
            if (all[k] == scene.difference_reference)
                current = int(k);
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
    if (ImGui::Checkbox("vsync", &c.vsync))
        vsync_changed = true;
    ImGui::SameLine();
    screenshot |= ImGui::Button("screenshot");
    ImGui::TextDisabled("%s", description.c_str());
    if (!preset_error.empty())
        ImGui::TextWrapped("preset: %s", preset_error.c_str());
    if (!shader_error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 90, 90, 255));
        ImGui::TextWrapped("shader error (the last good program stays in use):\n%s",
                           shader_error.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::End();
}

// The difference rows' figures, recomputed only when what they depend on changes (not every
// frame: each is thousands of double-precision evaluations).
struct DifferenceCache {
    std::vector<double> key;
    std::map<int, DifferenceStats> stats;

    const DifferenceStats& get(const GridScene& scene, int row)
    {
        std::vector<double> now = scene.sigmas;
        const glm::dvec3 l = grid_light_direction(scene);
        now.insert(now.end(), {l.x, l.y, l.z, scene.rho.y, double(scene.difference_reference.id),
                               double(scene.difference_reference.lut)});
        for (const Model& m : scene.rows)
            now.insert(now.end(), {double(m.id), double(m.lut)});
        if (now != key) {
            key = now;
            stats.clear();
        }
        auto it = stats.find(row);
        if (it == stats.end())
            it = stats.emplace(row, difference_stats(scene, row)).first;
        return it->second;
    }
};

// Labels, and the difference rows' colour bars with their figures, over the grid.
void overlay(const GridScene& scene, const Frame& frame, DifferenceCache& cache)
{
    const int width = frame.width, height = frame.height;
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    for (const Label& label : grid_labels(scene, frame)) {
        const ImVec2 size = ImGui::CalcTextSize(label.text.c_str());
        const float x = float(label.centred ? label.x - size.x / 2 : label.x);
        draw->AddText(ImVec2(x, float(label.y) - size.y / 2), IM_COL32(235, 235, 235, 255),
                      label.text.c_str());
    }
    const std::vector<SpherePlacement> spheres = layout_grid(scene, frame);
    for (int row : scene.difference_rows) {
        if (row >= int(scene.rows.size()))
            continue;
        const DifferenceStats& stats = cache.get(scene, row);
        double top = 0;
        for (const SpherePlacement& s : spheres)
            if (s.row == row)
                top = height - s.center_px.y + 10; // under the row's label
        const float x0 = float(std::min(frame.left_inset_px, 0.6 * width)) + 6, y0 = float(top),
                    w = 110, h = 8;
        for (int i = 0; i < 22; ++i)
            draw->AddRectFilled(ImVec2(x0 + w * i / 22, y0), ImVec2(x0 + w * (i + 1) / 22, y0 + h),
                                colour(ui::heat(i / 21.0f)));
        char text[96];
        std::snprintf(text, sizeof text, "0 .. %.3g\nmax %.3g, RMS %.3g", scene.difference_scale,
                      stats.max, stats.rms);
        draw->AddText(ImVec2(x0, y0 + h + 2), IM_COL32(235, 235, 235, 255), text);
    }
}

void help_window(bool& open)
{
    ImGui::SetNextWindowPos(ImVec2(380, 10), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("help (H)", &open, ImGuiWindowFlags_AlwaysAutoResize))
        ImGui::TextUnformatted(window_shortcuts());
    ImGui::End();
}

// The window's framebuffer as an 8-bit sRGB PNG (what the screen shows, controls included).
void write_window_framebuffer(int width, int height, const std::string& path,
                              const std::string& who)
{
    std::vector<unsigned char> rgb(size_t(width) * height * 3);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    write_srgb8_png(width, height, rgb, path, {{"renderer", who}, {"source", "onlab window"}});
}

} // namespace

int run_window(const WindowArgs& args)
{
    if (!args.screenshot.empty())
        check_writable(args.screenshot);
    const ShaderLibrary library(args.glsl_dir.empty() ? default_glsl_dir()
                                                      : fs::path(args.glsl_dir));
    platform::Window window(args.width, args.height, "onlab: Oren-Nayar laboratory");
    GridScene scene = args.scene;
    GridScene last_good = scene;
    Controls controls;
    controls.sigma_lo = float(scene.sigmas.front());
    controls.sigma_hi = float(scene.sigmas.back());
    controls.columns = int(scene.sigmas.size());
    controls.lut = std::any_of(scene.rows.begin(), scene.rows.end(), [](auto& m) { return m.lut; });
    window.set_vsync(args.frames == 0 && controls.vsync);

    const bool ui = !args.no_ui;
    if (ui) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr; // no imgui.ini left behind
        ImGui::StyleColorsDark();
        window.imgui_init();
        ImGui_ImplOpenGL3_Init("#version 330 core");
    }
    int fb_w = 0, fb_h = 0;
    window.framebuffer_size(fb_w, fb_h);
    auto renderer = std::make_unique<Renderer>(library, fb_w, fb_h);
    const std::string description = window.description();
    std::fprintf(stderr, "onlab window: %s; watching %s for changes\n", description.c_str(),
                 library.root().c_str());

    GlslWatch watch(library.root());
    auto last_check = std::chrono::steady_clock::now();
    std::string shader_error, preset_error;
    DifferenceCache difference_cache;
    double frame_ms = 0;
    int frame = 0, screenshots = 0, frames_since_reload = -1;
    while (!window.should_close()) {
        const auto start = std::chrono::steady_clock::now();
        window.poll_events();

        // Hot reload: poll the glsl directory four times a second.
        if (start - last_check > std::chrono::milliseconds(250)) {
            last_check = start;
            if (watch.changed()) {
                try {
                    renderer->reload_programs();
                    shader_error.clear();
                    std::fprintf(stderr, "onlab window: shaders reloaded\n");
                } catch (const UsageError& e) {
                    shader_error = e.what();
                    std::fprintf(stderr, "onlab window: %s\n", e.what());
                }
                if (frames_since_reload < 0)
                    frames_since_reload = 0;
            }
        }

        int w = 0, h = 0;
        window.framebuffer_size(w, h);
        if (w > 0 && h > 0 && (w != renderer->width() || h != renderer->height())) {
            renderer->resize(w, h);
            fb_w = w;
            fb_h = h;
        }

        bool vsync_changed = false, screenshot = false;
        if (ui) {
            ImGui_ImplOpenGL3_NewFrame();
            window.imgui_new_frame();
            ImGui::NewFrame();
            ImGuiIO& io = ImGui::GetIO();
            if (!io.WantCaptureKeyboard) {
                using namespace platform;
                if (ImGui::IsKeyPressed(kKeyH) || ImGui::IsKeyPressed(kKeyF1))
                    controls.help = !controls.help;
                if (ImGui::IsKeyPressed(kKeyU))
                    controls.hidden = !controls.hidden;
                if (ImGui::IsKeyPressed(kKey1))
                    load_preset(scene, "default", preset_error);
                if (ImGui::IsKeyPressed(kKey2))
                    load_preset(scene, "moon", preset_error);
                if (ImGui::IsKeyPressed(kKey3))
                    load_preset(scene, "grazing", preset_error);
                if (ImGui::IsKeyPressed(kKeyL)) {
                    controls.lut = !controls.lut;
                    for (Model& m : scene.rows)
                        m = with_lut(m, controls.lut);
                }
                if (ImGui::IsKeyPressed(kKeyV)) {
                    controls.vsync = !controls.vsync;
                    vsync_changed = true;
                }
                if (ImGui::IsKeyPressed(kKeyS) || ImGui::IsKeyPressed(kKeyF12))
                    screenshot = true;
                if (ImGui::IsKeyPressed(kKeyR))
                    scene.camera_yaw_deg = scene.camera_pitch_deg = 0;
                if (ImGui::IsKeyPressed(kKeyD)) {
                    if (scene.difference_rows.empty())
                        for (int r = 0; r < int(scene.rows.size()); ++r)
                            scene.difference_rows.push_back(r);
                    else
                        scene.difference_rows.clear();
                }
                if (ImGui::IsKeyDown(kKeyLeft))
                    scene.light_phi_deg += 1;
                if (ImGui::IsKeyDown(kKeyRight))
                    scene.light_phi_deg -= 1;
                if (ImGui::IsKeyDown(kKeyUp))
                    scene.light_theta_deg = std::max(0.0, scene.light_theta_deg - 0.5);
                if (ImGui::IsKeyDown(kKeyDown))
                    scene.light_theta_deg = std::min(180.0, scene.light_theta_deg + 0.5);
                if (ImGui::IsKeyPressed(kKeyEscape))
                    window.request_close();
            }
            if (!io.WantCaptureMouse) {
                if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
                    scene.camera_yaw_deg += io.MouseDelta.x * 0.4;
                    scene.camera_pitch_deg =
                        std::clamp(scene.camera_pitch_deg + io.MouseDelta.y * 0.4, -89.0, 89.0);
                }
                if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) {
                    scene.light_phi_deg -= io.MouseDelta.x * 0.4;
                    scene.light_theta_deg =
                        std::clamp(scene.light_theta_deg + io.MouseDelta.y * 0.3, 0.0, 180.0);
                }
            }
            scene.labels = !controls.hidden;
            renderer->set_left_inset(controls.hidden ? 0 : 400); // the panels' column
            if (!controls.hidden) {
                control_panel(scene, controls, shader_error, frame_ms, description, vsync_changed,
                              screenshot, preset_error);
                brdf_plot(scene, controls.plot_sigma);
            }
            if (controls.help)
                help_window(controls.help);
        }
        if (vsync_changed)
            window.set_vsync(controls.vsync);

        try {
            renderer->draw(scene);
            last_good = scene;
        } catch (const UsageError& e) { // a model whose program does not compile: keep the last
            shader_error = e.what();
            scene = last_good;
            renderer->draw(scene);
        }
        renderer->present();
        if (ui) {
            if (!controls.hidden)
                overlay(scene, {fb_w, fb_h, renderer->left_inset()}, difference_cache);
            ImGui::Render();
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        }
        if (screenshot) {
            char name[64];
            std::snprintf(name, sizeof name, "onlab-window-%d.png", ++screenshots);
            RenderInfo info;
            renderer->draw(scene, &info);
            write_image(renderer->read_color(), name,
                        {{"models", info.models},
                         {"sigmas", info.sigmas},
                         {"light", info.light},
                         {"renderer", description}});
            std::fprintf(stderr, "onlab window: wrote %s\n", name);
        }
        ++frame;
        if (frames_since_reload >= 0)
            ++frames_since_reload;
        if (args.frames > 0 && args.resize_width > 0 && frame == args.frames / 2)
            window.set_size(args.resize_width, args.resize_height);
        const bool last =
            (args.frames > 0 && frame >= args.frames) ||
            (args.exit_after_reload >= 0 && frames_since_reload > args.exit_after_reload);
        if (last && !args.screenshot.empty()) {
            write_window_framebuffer(fb_w, fb_h, args.screenshot, description);
            std::fprintf(stderr, "onlab window: wrote %s (%dx%d)\n", args.screenshot.c_str(), fb_w,
                         fb_h);
        }
        gl::check_error("the window's frame");
        window.swap_buffers();
        if (last)
            break;
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        frame_ms = frame == 1 ? ms : 0.9 * frame_ms + 0.1 * ms;
    }
    if (!args.report.empty()) {
        RenderInfo info;
        renderer->draw(last_good, &info);
        write_text_file(args.report, render_report_json(info));
    }
    if (ui) {
        ImGui_ImplOpenGL3_Shutdown();
        window.imgui_shutdown();
        ImGui::DestroyContext();
    }
    return 0;
}

} // namespace onlab
