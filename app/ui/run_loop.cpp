// The window's run loop: the demo's state from frame to frame, and one frame after another until
// Esc, the close button, --frames or --exit-after-reload ends it.
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <filesystem>
#include <memory>
#include <optional>

#include "base/errors.h"
#include "base/files.h"
#include "base/process_usage.h"
#include "gl/gl.h"
#include "gl/shader_source.h"
#include "platform/window.h"
#include "render/image_output.h"
#include "render/renderer.h"
#include "render/report.h"
#include "scene/label_layout.h"
#include "ui/brdf_plot.h"
#include "ui/controls.h"
#include "ui/demo.h"
#include "ui/difference_overlay.h"
#include "ui/hot_reload.h"
#include "ui/input.h"
#include "ui/screenshots.h"

namespace onlab {

namespace {

using Clock = std::chrono::steady_clock;

// Frames drawn after a change before the window rests: Dear ImGui settles hover and layout
// over a frame or two after the input that changed them.
constexpr int kSettleFrames = 3;
constexpr int kResourcesEvery = 20; // --resources: a line after each this many reloads
constexpr double kRestWaitS = 0.25; // the longest sleep at rest: the shader files' look-up period

// --idle-seconds: the process's own CPU time (getrusage, every thread) over a stretch at rest,
// once the first frames have settled; true when the stretch is over and the figure printed.
class IdleMeter {
  public:
    bool measure(double seconds, int frames_drawn, bool settled)
    {
        if (!start_ && !settled)
            return false;
        const Clock::time_point now = Clock::now();
        if (!start_) {
            start_ = now;
            cpu_start_ = cpu_seconds();
            frames_start_ = frames_drawn;
            return false;
        }
        const double wall = std::chrono::duration<double>(now - *start_).count();
        if (wall < seconds)
            return false;
        const double cpu = cpu_seconds() - cpu_start_;
        std::fprintf(stderr,
                     "onlab window: at rest %.2f%% of one core over %.1f s (getrusage: %.3f s of "
                     "CPU; %d frames drawn meanwhile)\n",
                     100 * cpu / wall, wall, cpu, frames_drawn - frames_start_);
        return true;
    }

  private:
    std::optional<Clock::time_point> start_;
    double cpu_start_ = 0;
    int frames_start_ = 0;
};

// Dear ImGui's context and both its backends (GLFW's through the window, OpenGL 3's), for as long
// as the window shows controls; torn down before the window and its context are.
class ImGuiSession {
  public:
    explicit ImGuiSession(platform::Window& window) : window_(window)
    {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr; // no imgui.ini left behind
        ImGui::StyleColorsDark();
        window_.imgui_init();
        ImGui_ImplOpenGL3_Init("#version 330 core");
    }
    ~ImGuiSession()
    {
        ImGui_ImplOpenGL3_Shutdown();
        window_.imgui_shutdown();
        ImGui::DestroyContext();
    }
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;

    void new_frame()
    {
        ImGui_ImplOpenGL3_NewFrame();
        window_.imgui_new_frame();
        ImGui::NewFrame();
    }
    void render()
    {
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }

  private:
    platform::Window& window_;
};

std::unique_ptr<Renderer> renderer_for(const ShaderLibrary& library, const platform::Window& w,
                                       const UserLimits& limits)
{
    int width = 0, height = 0;
    w.framebuffer_size(width, height);
    RenderOptions options; // an 8-bit window: RGBA16F is enough (render/renderer.h)
    options.color_format = GL_RGBA16F;
    options.user_limits = limits;
    return std::make_unique<Renderer>(library, width, height, options);
}

// One run of the window: what it keeps from frame to frame. Members are declared in the order
// they need each other (the window's context first), so they are destroyed in the safe order.
class Demo {
  public:
    Demo(const WindowArgs& args, const ShaderLibrary& library)
        : args_(args), window_(args.width, args.height, "onlab: Oren-Nayar laboratory"),
          imgui_(args.no_ui ? std::nullopt : std::make_optional<ImGuiSession>(window_)),
          renderer_(renderer_for(library, window_, args.user_limits)),
          description_(window_.description()), reload_(library.root()), scene_(args.scene),
          last_good_(scene_), controls_(ui::controls_for(scene_))
    {
        window_.framebuffer_size(fb_w_, fb_h_);
        controls_.start_collapsed = window_starts_collapsed(fb_w_, fb_h_);
        controls_.panel_collapsed = controls_.plot_collapsed = controls_.start_collapsed;
        window_.set_vsync(args.frames == 0 && controls_.vsync); // scripted runs as fast as they can
    }

    // "watching" once the first frame has drawn: its programs compiled from the files as they
    // were, so that any change after this line is a reload (before it, a broken file fails the
    // start, and a slow first frame, as in a coverage build, would turn an edit into that).
    void run()
    {
        while (!window_.should_close()) {
            const bool draw_now = should_draw();
            if (args_.idle_seconds > 0 &&
                idle_.measure(args_.idle_seconds, frame_, settle_frames_ == 0))
                break;
            const bool last = draw_now && frame();
            if (draw_now && frame_ == 1)
                std::fprintf(stderr, "onlab window: %s; watching %s for changes\n",
                             description_.c_str(), reload_.watched(*renderer_).c_str());
            if (last)
                break;
        }
        if (args_.move_light)
            print_frame_times();
    }

    // --report: what the last frame that drew created, staged with --screenshot's picture; then
    // both renamed into place, or neither.
    void write_outputs()
    {
        if (!args_.report.empty()) {
            RenderInfo info;
            renderer_->draw(last_good_, &info);
            outputs_.stage(args_.report, render_report_json(info));
        }
        outputs_.commit();
        if (!wrote_.empty())
            std::fprintf(stderr, "%s\n", wrote_.c_str());
    }

  private:
    bool should_draw();
    bool frame();
    bool reload_and_resize(Clock::time_point now);
    void print_frame_times() const;
    void print_resources() const;
    ui::Requests ui_frame();
    void draw();
    void screenshot();
    bool is_last() const
    {
        return (args_.frames > 0 && frame_ >= args_.frames) ||
               (args_.exit_after_reload >= 0 && frames_since_reload_ > args_.exit_after_reload);
    }

    const WindowArgs& args_;
    platform::Window window_;
    std::optional<ImGuiSession> imgui_; // none with --no-ui
    std::unique_ptr<Renderer> renderer_;
    const std::string description_;
    ui::HotReload reload_;
    GridScene scene_, last_good_; // last_good_: the last scene whose programs all compiled
    ui::Controls controls_;
    ui::DifferenceCache difference_cache_;
    std::string shader_error_, preset_error_;
    int fb_w_ = 0, fb_h_ = 0;
    double frame_ms_ = 0; // smoothed
    int frame_ = 0, screenshots_ = 0;
    int reloads_ = 0, reloads_printed_ = 0; // the last count --resources printed at
    int frames_since_reload_ = -1; // -1 until the first reload (--exit-after-reload counts these)
    int settle_frames_ = kSettleFrames; // frames still to draw after the last change
    std::vector<double> frame_gaps_ms_; // --move-light: from each frame's start to the next's
    std::optional<Clock::time_point> last_start_;
    IdleMeter idle_;
    Outputs outputs_;   // --screenshot and --report, written once the run is over
    std::string wrote_; // the line that says so
};

// Whether to draw now. A scripted, moving or settling window always does; at rest, only once an
// event, a changed shader file or a resize arrives: it sleeps in the window system's wait, a
// quarter second at most, so that the shader files are looked at four times a second without a
// busy loop (the frame's cost is the renderer's, and at rest nothing is drawn).
bool Demo::should_draw()
{
    const bool held = window_.key_down(platform::Key::left) ||
                      window_.key_down(platform::Key::right) ||
                      window_.key_down(platform::Key::up) || window_.key_down(platform::Key::down);
    const bool continuous = args_.frames > 0 || args_.exit_after_reload >= 0 || args_.move_light ||
                            settle_frames_ > 0 || held;
    const bool event = continuous ? window_.poll_events() : window_.wait_events(kRestWaitS);
    const bool changed = reload_and_resize(Clock::now());
    if (event || changed)
        settle_frames_ = kSettleFrames;
    return continuous || event || changed;
}

// One frame; true if it was the last one asked for.
bool Demo::frame()
{
    const Clock::time_point start = Clock::now();
    if (args_.move_light) {
        if (last_start_ && frame_ > kSettleFrames)
            frame_gaps_ms_.push_back(
                std::chrono::duration<double, std::milli>(start - *last_start_).count());
        last_start_ = start;
        scene_.light_phi_deg = std::fmod(scene_.light_phi_deg + 1.0, 360.0);
    }
    if (settle_frames_ > 0)
        --settle_frames_;
    const ui::Requests asked = imgui_ ? ui_frame() : ui::Requests{};
    if (asked.vsync_changed)
        window_.set_vsync(controls_.vsync);
    if (asked.quit)
        window_.request_close();
    draw();
    if (imgui_) {
        if (!controls_.hidden)
            ui::overlay(scene_, {fb_w_, fb_h_, renderer_->left_inset()}, difference_cache_);
        imgui_->render();
    }
    if (asked.screenshot)
        screenshot();
    ++frame_;
    if (frames_since_reload_ >= 0)
        ++frames_since_reload_;
    if (args_.frames > 0 && args_.resize_width > 0 && frame_ == args_.frames / 2)
        window_.set_size(args_.resize_width, args_.resize_height);
    const bool last = is_last();
    if (last && !args_.screenshot.empty()) {
        ui::write_window_framebuffer(outputs_, fb_w_, fb_h_, args_.screenshot, description_);
        wrote_ = "onlab window: wrote " + args_.screenshot + " (" + std::to_string(fb_w_) + "x" +
                 std::to_string(fb_h_) + ")";
    }
    gl::check_error("the window's frame");
    window_.swap_buffers();
    // After the first frame has made what every frame uses, at the first frame after each
    // kResourcesEvery reloads (a soak's growth after the first reloads' step), and at the last.
    const bool reload_mark = reloads_ % kResourcesEvery == 0 && reloads_ != reloads_printed_;
    if (args_.resources && (frame_ == 1 || reload_mark || last)) {
        print_resources();
        reloads_printed_ = reloads_;
    }
    if (!last) {
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        frame_ms_ = frame_ == 1 ? ms : 0.9 * frame_ms_ + 0.1 * ms;
    }
    return last;
}

bool Demo::reload_and_resize(Clock::time_point now)
{
    const ui::ReloadResult reload = reload_.poll(*renderer_, now);
    bool changed = reload.reloaded;
    if (reload.reloaded) {
        ++reloads_;
        shader_error_ = reload.error;
        if (frames_since_reload_ < 0)
            frames_since_reload_ = 0;
    }
    int w = 0, h = 0;
    window_.framebuffer_size(w, h);
    if (w > 0 && h > 0 && (w != renderer_->width() || h != renderer_->height())) {
        renderer_->resize(w, h);
        fb_w_ = w;
        fb_h_ = h;
        changed = true;
    }
    return changed;
}

void Demo::print_frame_times() const
{
    if (frame_gaps_ms_.empty())
        return;
    std::vector<double> ms = frame_gaps_ms_;
    std::sort(ms.begin(), ms.end());
    const auto at = [&](double q) { return ms[std::min(ms.size() - 1, size_t(q * ms.size()))]; };
    std::fprintf(stderr,
                 "onlab window: %zu frames with the light moving every frame, %dx%d, controls %s: "
                 "median %.2f ms, p95 %.2f ms (frame start to frame start)\n",
                 ms.size(), fb_w_, fb_h_, imgui_ && !controls_.hidden ? "shown" : "hidden", at(0.5),
                 at(0.95));
}

void Demo::print_resources() const
{
    const ResidentMemory r = resident_memory();
    std::fprintf(stderr,
                 "onlab window: frame %d (%d reloads): %ld live GL objects, RSS %.1f MiB "
                 "(anonymous %.1f, file-backed %.1f, shared %.1f)\n",
                 frame_, reloads_, gl::Object::live(), r.total(), r.anonymous, r.file, r.shared);
}

// ImGui's frame: the shortcuts and drags, then the panels (which leave a column on the left).
ui::Requests Demo::ui_frame()
{
    imgui_->new_frame();
    ui::Requests asked = ui::handle_keys(window_, scene_, controls_);
    ui::handle_mouse(scene_);
    if (!asked.preset_error.empty())
        preset_error_ = asked.preset_error;
    scene_.labels = !controls_.hidden;
    // The panels' column, as wide as the panels drew last frame (narrow title bars if collapsed).
    const bool collapsed = controls_.panel_collapsed && controls_.plot_collapsed;
    renderer_->set_left_inset(controls_.hidden ? 0 : window_left_inset(collapsed));
    if (!controls_.hidden) {
        asked |= ui::control_panel(
            scene_, controls_,
            {frame_ms_, description_, shader_error_, preset_error_, &renderer_->user_shaders()});
        ui::brdf_plot(scene_, controls_);
    }
    if (!asked.preset_error.empty())
        preset_error_ = asked.preset_error;
    if (controls_.help)
        ui::help_window(controls_.help);
    return asked;
}

// The grid; a model whose program does not compile puts the last good scene back.
void Demo::draw()
{
    try {
        renderer_->draw(scene_);
        last_good_ = scene_;
    } catch (const UsageError& e) {
        shader_error_ = e.what();
        scene_ = last_good_;
        renderer_->draw(scene_);
    }
    renderer_->present();
}

void Demo::screenshot()
{
    char name[64];
    std::snprintf(name, sizeof name, "onlab-window-%d.png", ++screenshots_);
    ui::write_grid_screenshot(*renderer_, scene_, name, description_);
    std::fprintf(stderr, "onlab window: wrote %s\n", name);
}

} // namespace

int run_window(const WindowArgs& args)
{
    if (!args.screenshot.empty())
        check_writable(args.screenshot);
    const ShaderLibrary library(args.glsl_dir.empty() ? default_glsl_dir()
                                                      : std::filesystem::path(args.glsl_dir));
    Demo demo(args, library);
    demo.run();
    demo.write_outputs();
    return 0;
}

} // namespace onlab
