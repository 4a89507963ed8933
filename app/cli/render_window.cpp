// onlab render and onlab window: the grid options into a scene, then the headless image or the
// live window.
#include "cli/render_window.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "base/errors.h"
#include "base/files.h"
#include "base/format.h"
#include "cli/shared_options.h"
#include "cli/sweep.h"
#include "cli/user_child.h"
#include "cli/user_options.h"
#include "platform/headless.h"
#include "render/image_output.h"
#include "render/labels.h"
#include "render/renderer.h"
#include "render/report.h"
#include "scene/difference_stats.h"
#include "scene/scene_file.h"
#include "studies/error_budget.h"

namespace fs = std::filesystem;

namespace onlab {

std::string default_reference()
{
    const GridScene defaults;
    return defaults.difference_reference.name();
}

std::string default_difference_scale()
{
    const GridScene defaults;
    return format_number(defaults.difference_scale);
}

namespace {

// --max-error E: each material gets the cheapest model whose measured error stays within E.
void apply_max_error(const RenderArgs& a, GridScene& scene)
{
    const std::optional<double> e = parse_finite(a.max_error);
    if (!e || *e < 0)
        throw UsageError("--max-error '" + a.max_error +
                         "': a number >= 0 expected, in pi Lr/(rho E0)");
    const fs::path table = a.error_table.empty() ? default_error_table() : fs::path(a.error_table);
    apply_error_budget(scene, load_error_table(table), *e, table.filename().string());
}

// --allow-models: each an existing folder, and only with --scene (it widens only a scene file's
// confinement; a --models file:PATH is the user's own choice, read where it says).
std::vector<fs::path> allowed_model_dirs(const RenderArgs& a)
{
    std::vector<fs::path> dirs;
    for (const std::string& dir : a.allow_models) {
        if (a.scene.empty())
            throw UsageError("--allow-models '" + printable(dir) +
                             "' without --scene: it widens only a scene file's folder");
        std::error_code error;
        if (!fs::is_directory(dir, error))
            throw UsageError("--allow-models '" + printable(dir) + "': not a folder");
        dirs.push_back(dir);
    }
    return dirs;
}

// The scene file, or the default scene; the grid options may not override a scene file.
GridScene base_scene(const RenderArgs& a)
{
    const std::vector<fs::path> model_dirs = allowed_model_dirs(a);
    if (a.scene.empty()) {
        GridScene scene;
        scene.labels = true; // render labels its images unless told not to
        scene.rows_origin = a.models.empty() ? "the default rows" : "--models";
        return scene;
    }
    for (const auto& [name, value] :
         {std::pair<const char*, const std::string*>{"--models", &a.models},
          {"--sigmas", &a.sigmas},
          {"--roughness", &a.roughness},
          {"--light", &a.light},
          {"--rho", &a.rho}})
        if (!value->empty())
            throw UsageError(std::string(name) + " with --scene: the scene file sets it");
    return load_scene(a.scene, model_dirs);
}

// Prints max_error_note's note, if any: a choice the user's options leave to onlab is said.
void print_max_error_note(const RenderArgs& a)
{
    const std::string note = max_error_note(a);
    if (!note.empty())
        std::fprintf(stderr, "onlab: note: %s\n", note.c_str());
}

// The scene's user models (rows, free spheres) loaded once each and checked with --param's
// values, which the scene then carries; and refused in the difference view.
void check_user_models(GridScene& scene, const std::vector<std::string>& raw,
                       const UserLimits& limits)
{
    std::vector<Model> users;
    const auto add = [&](const Model& m) {
        if (m.is_user() && std::find(users.begin(), users.end(), m) == users.end())
            users.push_back(m);
    };
    for (const Model& m : scene.rows)
        add(m);
    for (const FreeSphere& s : scene.spheres)
        add(s.model);
    scene.user_params = user_params(raw);
    load_user_models(users, scene.user_params, limits);
    check_user_difference(scene);
}

} // namespace

std::vector<Model> scene_models(const GridScene& scene)
{
    std::vector<Model> models = scene.rows;
    for (const FreeSphere& s : scene.spheres)
        models.push_back(s.model);
    return models;
}

bool has_user_model(const GridScene& scene)
{
    const std::vector<Model> models = scene_models(scene);
    return std::any_of(models.begin(), models.end(), [](const Model& m) { return m.is_user(); });
}

std::string max_error_note(const RenderArgs& a)
{
    if (a.max_error.empty() || a.models.empty())
        return "";
    return "--max-error chooses every sphere's model (the cheapest within the budget, of the "
           "models the error table measured); --models '" +
           printable(a.models) + "' sets only the number of rows";
}

GridScene scene_from(const RenderArgs& a)
{
    GridScene scene = base_scene(a);
    if (!a.models.empty())
        scene.rows = for_option("--models", [&] { return parse_model_list(a.models); });
    if (const auto given = sigmas_or_roughness(a.sigmas, a.roughness, "the columns")) {
        scene.sigmas = given->sigmas;
        scene.roughness_unit = given->unit;
    }
    if (!a.light.empty()) {
        const LightAngles light = parse_light("--light", a.light);
        scene.light_theta_deg = light.theta_deg;
        scene.light_phi_deg = light.phi_deg;
    }
    if (!a.rho.empty())
        scene.rho = glm::dvec3(parse_rho("--rho", a.rho));
    if (!a.lut_size.empty()) // else the scene file's, or the default
        scene.lut_size = parse_whole("--lut-size", a.lut_size, kMinLutSize, kMaxLutSize);
    scene.labels = scene.labels && !a.no_labels;
    if (!a.difference.empty())
        scene.difference_rows =
            parse_indices("--difference", a.difference, int(scene.rows.size()), "row");
    scene.difference_reference = parse_model(a.reference);
    const std::optional<double> scale = parse_finite(a.difference_scale);
    if (!scale || *scale <= 0)
        throw UsageError("--difference-scale '" + a.difference_scale +
                         "': a positive number expected");
    scene.difference_scale = *scale;
    if (!a.max_error.empty())
        apply_max_error(a, scene);
    check_user_models(scene, a.params, a.limits);
    return scene;
}

RenderJob render_job(const RenderArgs& a)
{
    RenderJob job{parse_size("--size", a.size), scene_from(a), fs::path(a.out)};
    for_option("--out", [&] { check_not_standard_output(job.out); });
    if (a.out == kDefaultRenderOut)
        fs::create_directories(job.out.parent_path());
    if (a.sweep.empty()) {
        for_option("--out", [&] { check_image_extension(job.out); });
    } else {
        const Sweep sweep = parse_sweep(a.sweep); // its refusal before any work
        // A GIF's frames are held until it is written, in float: a bound on their memory (2 GB).
        // So are a sequence's that a user model's child sends back (cli/user_child.h).
        const double pixels = double(sweep.frames) * job.size.width * job.size.height;
        if (sweep_is_gif(job.out) && pixels > 1.5e8)
            throw UsageError("--sweep '" + printable(a.sweep) +
                             "': " + std::to_string(sweep.frames) + " frames of " + a.size +
                             " are too many for one GIF (at most 1.5e8 pixels in all); write a "
                             "numbered sequence instead (--out frames/f-%03d.png)");
        if (has_user_model(job.scene) && pixels > 1.5e8)
            throw UsageError("--sweep '" + printable(a.sweep) +
                             "': " + std::to_string(sweep.frames) + " frames of " + a.size +
                             " are too many to come back from a user model's child process (at "
                             "most 1.5e8 pixels in all); split the sweep into shorter ones");
        if (!sweep_is_gif(job.out)) {
            for_option("--out", [&] { check_image_extension(sweep_frame_path(job.out, 0)); });
            for (int k = 0; k < sweep.frames; ++k) // a link among the frames' names: refused now
                check_output_path(sweep_frame_path(job.out, k));
        }
    }
    // Before the work, not after it.
    check_output_paths({{"--out", job.out.string()}, {"--report", a.report}});
    print_max_error_note(a); // once every option is good: a refusal stays one line
    return job;
}

WindowArgs window_args_from(const WindowCliArgs& a)
{
    WindowArgs w;
    w.scene = scene_from(a.grid);
    const Size size = parse_size("--size", a.grid.size);
    w.width = size.width;
    w.height = size.height;
    w.glsl_dir = a.grid.glsl_dir;
    w.user_limits = a.grid.limits;
    w.report = a.grid.report;
    check_output_paths({{"--report", w.report}}); // --screenshot's: run_window's, at the start
    w.frames = a.frames == "0" ? 0 : parse_positive_int("--frames", a.frames, 10000000);
    w.screenshot = a.screenshot;
    if (!w.screenshot.empty() && w.frames == 0 && a.exit_after_reload.empty())
        throw UsageError("--screenshot needs --frames N (the frame to capture)");
    if (!w.screenshot.empty())
        for_option("--screenshot", [&] { check_not_standard_output(w.screenshot); });
    if (!w.screenshot.empty() && lower_extension(w.screenshot) != ".png")
        throw UsageError("--screenshot '" + printable(w.screenshot) +
                         "': the window's framebuffer is written as .png (8-bit sRGB, as shown); "
                         "`onlab render --out x.exr` writes linear float");
    w.no_ui = a.no_ui;
    if (w.no_ui) // the grid alone, as `render --no-labels` draws it: no band kept for labels
        w.scene.labels = false;
    if (!a.resize.empty()) {
        const Size r = parse_size("--resize", a.resize);
        w.resize_width = r.width;
        w.resize_height = r.height;
    }
    if (!a.exit_after_reload.empty())
        w.exit_after_reload =
            a.exit_after_reload == "0"
                ? 0
                : parse_positive_int("--exit-after-reload", a.exit_after_reload, 100000);
    w.move_light = a.move_light;
    w.resources = a.resources;
    if (!a.idle_seconds.empty()) {
        const std::optional<double> idle = parse_finite(a.idle_seconds);
        if (!idle || !(*idle > 0) || *idle > 3600)
            throw UsageError("--idle-seconds '" + printable(a.idle_seconds) +
                             "': expected seconds, more than 0 and at most 3600");
        w.idle_seconds = *idle;
        if (w.frames > 0)
            throw UsageError("--idle-seconds and --frames: the one rests, the other draws");
    }
    print_max_error_note(a.grid); // once every option is good: a refusal stays one line
    return w;
}

int run_window_command(const WindowCliArgs& a)
{
    const WindowArgs w = window_args_from(a);
    // A user model's window runs in a child, made before any GL context or window: its memory
    // bounded and a driver's crash one line. Its time is not: a window stays open until closed.
    const UserChild child = user_child(scene_models(w.scene), a.grid.limits, 0, "drawing");
    if (!child.isolated)
        return run_window(w);
    return std::stoi(run_isolated([&] { return std::to_string(run_window(w)); }, child.limits));
}

} // namespace onlab
