// `onlab render` and `onlab window`: the sphere grid drawn headless into an image, or live in a
// window; both read the same grid options into a scene.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "base/isolate.h"
#include "base/parse.h"
#include "scene/scene.h"
#include "ui/demo.h"
#include "user/user_shader.h"

namespace onlab {

constexpr const char* kDefaultRenderOut = "screenshots/render.png";

// GridScene's own defaults for the difference view, as --reference and --difference-scale write
// them.
std::string default_reference();
std::string default_difference_scale();

// The grid options of render (and window), as given.
struct RenderArgs {
    std::string out = kDefaultRenderOut, size = "1280x720", models, sigmas, light, rho, glsl_dir;
    std::string lut_size, difference;
    std::string reference = default_reference(), difference_scale = default_difference_scale();
    std::string scene, report, max_error, error_table;
    std::string roughness; // --roughness: the columns as r in [0, 1] instead of --sigmas
    std::string sweep;     // --sweep PARAM=FROM:TO:N (render only)
    bool labels = false;   // --labels: the default since labels are drawn unless --no-labels
    bool no_labels = false;
    std::vector<std::string> params; // --param NAME=VALUE of user models (file:PATH rows)
    UserLimits limits; // --max-source-size, --compile-timeout, --eval-timeout, ... of user models
    // --timeout (render only): a user model's child's wall clock
    double timeout = kDefaultTimeoutSeconds;
    std::vector<std::string> allow_models; // --allow-models DIR: more folders for --scene's file:
};

// Window's options, as given: the grid's and its own.
struct WindowCliArgs {
    RenderArgs grid;
    std::string frames = "0", screenshot, resize, exit_after_reload, idle_seconds;
    bool no_ui = false, move_light = false, resources = false;
};

// The scene the grid options describe: a scene file (--scene) or the grid options, then the
// difference view and the error budget (--max-error), and the user models' --param values. Throws
// UsageError naming the option; every user model's file is loaded and checked with its --param
// values, and refused in the difference view (render/renderer.h), before any work.
GridScene scene_from(const RenderArgs& a);

// The note that render and window print on stderr ("onlab: note: ...") when --max-error and
// --models are both given: the budget chooses every sphere's model, so --models' names are not
// drawn, only their count of rows kept. "" otherwise.
std::string max_error_note(const RenderArgs& a);

// The models a scene draws: its rows, then its free spheres' (a user model's, file:PATH, among
// them make render and window run their GL work in a child process: cli/user_child.h).
std::vector<Model> scene_models(const GridScene& scene);
bool has_user_model(const GridScene& scene);

// What render draws and writes, checked before any work: the frame size, the scene, the output
// path (writable, an image extension) and --report's path. Creates screenshots/ when --out is
// left at its default.
struct RenderJob {
    Size size;
    GridScene scene;
    std::filesystem::path out;
};
RenderJob render_job(const RenderArgs& a);

// Window's options checked into the window's arguments. --screenshot is .png only: the window's
// framebuffer is 8-bit sRGB, already encoded for display, which an .exr (linear float) would
// mislabel.
WindowArgs window_args_from(const WindowCliArgs& a);

int run_render(const RenderArgs& a, const std::string& platform_name);
int run_window_command(const WindowCliArgs& a);

} // namespace onlab
