// onlab render and onlab window: the grid options into a scene, then the headless image or the
// live window.
#include "cli/render_window.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "base/errors.h"
#include "base/files.h"
#include "cli/shared_options.h"
#include "cli/sweep.h"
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

namespace {

// --max-error E: each material gets the cheapest model whose measured error stays within E.
void apply_max_error(const RenderArgs& a, GridScene& scene)
{
    double e = 0;
    if (!parse_finite(a.max_error, e) || e < 0)
        throw UsageError("--max-error '" + a.max_error +
                         "': a number >= 0 expected, in pi Lr/(rho E0)");
    const fs::path table = a.error_table.empty() ? default_error_table() : fs::path(a.error_table);
    apply_error_budget(scene, load_error_table(table), e, table.filename().string());
}

// The scene file, or the default scene; the grid options may not override a scene file.
GridScene base_scene(const RenderArgs& a)
{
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
    return load_scene(a.scene);
}

// Prints max_error_note's note, if any: a choice the user's options leave to onlab is said.
void print_max_error_note(const RenderArgs& a)
{
    const std::string note = max_error_note(a);
    if (!note.empty())
        std::fprintf(stderr, "onlab: note: %s\n", note.c_str());
}

// The difference rows' figures, as the window shows them: once per row, for the labels and the
// metadata alike.
std::map<int, DifferenceStats> difference_rows_stats(const GridScene& scene)
{
    std::map<int, DifferenceStats> stats;
    for (int row : scene.difference_rows)
        if (row < int(scene.rows.size()) && !stats.count(row))
            stats.emplace(row, difference_stats(scene, row));
    return stats;
}

// The difference rows' figures in the image's metadata, in row order.
void add_difference_metadata(const GridScene& scene, const std::map<int, DifferenceStats>& stats,
                             Metadata& metadata)
{
    if (stats.empty())
        return;
    const auto number = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", v);
        return std::string(text);
    };
    const std::string unit = "pi Lr/(rho E0)";
    metadata.push_back({"difference_scale", number(scene.difference_scale) + " (" + unit +
                                                ", the heat map's top: white)"});
    for (const auto& [row, s] : stats) {
        const std::string key = "difference_row" + std::to_string(row);
        metadata.push_back({key, "|" + scene.rows[row].name() + " - " +
                                     scene.difference_reference.name() + "| in " + unit +
                                     ", over the visible disc of every sphere of the row, on the "
                                     "double reference"});
        metadata.push_back({key + "_max", number(s.max)});
        metadata.push_back({key + "_rms", number(s.rms)});
        metadata.push_back({key + "_saturated", s.max > scene.difference_scale
                                                    ? "yes (the max is beyond the heat map's top)"
                                                    : "no"});
    }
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
    if (!a.light.empty())
        parse_light("--light", a.light, scene.light_theta_deg, scene.light_phi_deg);
    if (!a.rho.empty())
        scene.rho = glm::dvec3(parse_rho("--rho", a.rho));
    if (!a.lut_size.empty()) // else the scene file's, or the default
        scene.lut_size = parse_whole("--lut-size", a.lut_size, kMinLutSize, kMaxLutSize);
    scene.labels = scene.labels && !a.no_labels;
    if (!a.difference.empty())
        scene.difference_rows =
            parse_indices("--difference", a.difference, int(scene.rows.size()), "row");
    scene.difference_reference = parse_model(a.reference);
    double scale = 0;
    if (!parse_finite(a.difference_scale, scale) || scale <= 0)
        throw UsageError("--difference-scale '" + a.difference_scale +
                         "': a positive number expected");
    scene.difference_scale = scale;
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
        const double pixels = double(sweep.frames) * job.size.width * job.size.height;
        if (sweep_is_gif(job.out) && pixels > 1.5e8)
            throw UsageError("--sweep '" + printable(a.sweep) +
                             "': " + std::to_string(sweep.frames) + " frames of " + a.size +
                             " are too many for one GIF (at most 1.5e8 pixels in all); write a "
                             "numbered sequence instead (--out frames/f-%03d.png)");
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

namespace {

// One image as render writes it: drawn, labelled unless the scene says not, and its metadata.
struct Rendered {
    Image image;
    Metadata metadata;
    RenderInfo info;
};

Rendered render_image(Renderer& renderer, const GridScene& scene, const std::string& platform)
{
    Rendered out;
    out.image = renderer.render(scene, &out.info);
    const RenderInfo& info = out.info;
    const std::map<int, DifferenceStats> stats = difference_rows_stats(scene);
    if (scene.labels)
        draw_labels(out.image, render_labels(scene, out.image.width, out.image.height,
                                             [&](int row) { return stats.at(row); }));
    std::ostringstream rho;
    rho << scene.rho.y;
    std::string luts;
    for (const std::string& lut : info.luts)
        luts += (luts.empty() ? "" : " + ") + lut;
    out.metadata = {{"models", info.models},
                    {"sigmas", info.sigmas + " (facet slope standard deviation, radians)"},
                    {"light", info.light},
                    {"rho", rho.str()},
                    {"irradiance", "pi (a Lambert surface facing the light shows rho)"},
                    {"renderer", platform},
                    {"sphere_segments", std::to_string(info.sphere_segments)},
                    {"luts", luts.empty() ? "none" : luts}};
    if (scene.roughness_unit == RoughnessUnit::r) {
        std::string rs;
        for (double sigma : scene.sigmas) {
            char text[32];
            std::snprintf(text, sizeof text, "%s%.6g", rs.empty() ? "" : ",",
                          fon_r_of_sigma(sigma));
            rs += text;
        }
        out.metadata.push_back({"roughness_r", rs + " (r in [0, 1], docs/roughness.md)"});
    }
    if (!scene.caption.empty())
        out.metadata.push_back({"caption", scene.caption});
    add_difference_metadata(scene, stats, out.metadata);
    return out;
}

// --sweep: every frame through the same renderer, into one GIF or one file a frame, staged in
// `outputs`: a frame that cannot be written leaves none of the sequence.
void write_sweep(Outputs& outputs, Renderer& renderer, const RenderJob& job,
                 const std::string& text, const std::string& platform)
{
    const Sweep sweep = parse_sweep(text);
    std::vector<Image> frames;
    Metadata metadata;
    for (int k = 0; k < sweep.frames; ++k) {
        Rendered r = render_image(renderer, sweep_frame(job.scene, sweep, k), platform);
        if (!sweep_is_gif(job.out)) {
            write_image(outputs, r.image, sweep_frame_path(job.out, k), r.metadata);
            continue;
        }
        metadata = r.metadata;
        frames.push_back(std::move(r.image));
    }
    if (sweep_is_gif(job.out)) {
        metadata.back() = {"sweep", text}; // the caption names one frame; the file holds all
        write_gif(outputs, frames, job.out, metadata, 6);
    }
}

} // namespace

int run_render(const RenderArgs& a, const std::string& platform_name)
{
    const platform::HeadlessPlatform platform_kind = headless_platform(platform_name);
    const RenderJob job = render_job(a);
    const ShaderLibrary library(glsl_dir_or_default(a.glsl_dir));

    platform::HeadlessContext context(platform_kind);
    // 8-bit output (PNG, GIF) needs no more than RGBA16F; an EXR keeps RGBA32F's floats
    // (render/renderer.h).
    RenderOptions options;
    options.user_limits = a.limits;
    if (const std::string ext = lower_extension(job.out); ext == ".png" || ext == ".gif")
        options.color_format = GL_RGBA16F;
    Renderer renderer = for_option(
        "--size", [&] { return Renderer(library, job.size.width, job.size.height, options); });
    std::string renderer_name;
    Outputs outputs;
    if (!a.sweep.empty()) {
        write_sweep(outputs, renderer, job, a.sweep, context.description());
        outputs.commit();
        std::fprintf(stderr, "onlab: wrote %s (%dx%d, sweep %s: %d frames)\n",
                     job.out.string().c_str(), job.size.width, job.size.height, a.sweep.c_str(),
                     parse_sweep(a.sweep).frames);
        return 0;
    }
    const Rendered r = render_image(renderer, job.scene, context.description());
    // The image and its report renamed together: a report never describes an image that failed,
    // and a report that fails leaves no image.
    write_image(outputs, r.image, job.out, r.metadata);
    stage_if_given(outputs, a.report, render_report_json(r.info));
    outputs.commit();
    std::fprintf(stderr, "onlab: wrote %s (%dx%d, %s)\n", job.out.string().c_str(), job.size.width,
                 job.size.height, r.info.renderer.c_str());
    return 0;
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
        if (!parse_finite(a.idle_seconds, w.idle_seconds) || !(w.idle_seconds > 0) ||
            w.idle_seconds > 3600)
            throw UsageError("--idle-seconds '" + printable(a.idle_seconds) +
                             "': expected seconds, more than 0 and at most 3600");
        if (w.frames > 0)
            throw UsageError("--idle-seconds and --frames: the one rests, the other draws");
    }
    print_max_error_note(a.grid); // once every option is good: a refusal stays one line
    return w;
}

int run_window_command(const WindowCliArgs& a) { return run_window(window_args_from(a)); }

} // namespace onlab
