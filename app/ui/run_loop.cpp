// The window's run loop: the demo's state from frame to frame, and one frame after another until
// Esc, the close button, --frames or --exit-after-reload ends it.
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "base/errors.h"
#include "base/files.h"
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

std::unique_ptr<Renderer> renderer_for(const ShaderLibrary& library, const platform::Window& w)
{
    int width = 0, height = 0;
    w.framebuffer_size(width, height);
    return std::make_unique<Renderer>(library, width, height);
}

// One run of the window: what it keeps from frame to frame. Members are declared in the order
// they need each other (the window's context first), so they are destroyed in the safe order.
class Demo {
  public:
    Demo(const WindowArgs& args, const ShaderLibrary& library)
        : args_(args), window_(args.width, args.height, "onlab: Oren-Nayar laboratory"),
          imgui_(args.no_ui ? std::nullopt : std::make_optional<ImGuiSession>(window_)),
          renderer_(renderer_for(library, window_)), description_(window_.description()),
          watched_(library.root()), reload_(library.root()), scene_(args.scene), last_good_(scene_),
          controls_(ui::controls_for(scene_))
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
            const bool last = frame();
            if (frame_ == 1)
                std::fprintf(stderr, "onlab window: %s; watching %s for changes\n",
                             description_.c_str(), watched_.c_str());
            if (last)
                break;
        }
    }

    // --report: what the last frame that drew created.
    void write_report()
    {
        RenderInfo info;
        renderer_->draw(last_good_, &info);
        write_text_file(args_.report, render_report_json(info));
    }

  private:
    bool frame();
    void reload_and_resize(Clock::time_point now);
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
    const std::filesystem::path watched_; // the glsl directory, for the "watching" line
    ui::HotReload reload_;
    GridScene scene_, last_good_; // last_good_: the last scene whose programs all compiled
    ui::Controls controls_;
    ui::DifferenceCache difference_cache_;
    std::string shader_error_, preset_error_;
    int fb_w_ = 0, fb_h_ = 0;
    double frame_ms_ = 0; // smoothed
    int frame_ = 0, screenshots_ = 0;
    int frames_since_reload_ = -1; // -1 until the first reload (--exit-after-reload counts these)
};

// One frame; true if it was the last one asked for.
bool Demo::frame()
{
    const Clock::time_point start = Clock::now();
    window_.poll_events();
    reload_and_resize(start);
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
        ui::write_window_framebuffer(fb_w_, fb_h_, args_.screenshot, description_);
        std::fprintf(stderr, "onlab window: wrote %s (%dx%d)\n", args_.screenshot.c_str(), fb_w_,
                     fb_h_);
    }
    gl::check_error("the window's frame");
    window_.swap_buffers();
    if (!last) {
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        frame_ms_ = frame_ == 1 ? ms : 0.9 * frame_ms_ + 0.1 * ms;
    }
    return last;
}

void Demo::reload_and_resize(Clock::time_point now)
{
    const ui::ReloadResult reload = reload_.poll(*renderer_, now);
    if (reload.reloaded) {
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
    }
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
        asked |= ui::control_panel(scene_, controls_,
                                   {frame_ms_, description_, shader_error_, preset_error_});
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
    if (!args.report.empty())
        demo.write_report();
    return 0;
}

} // namespace onlab
