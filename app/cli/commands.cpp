// Subcommands: argument parsing with CLI11, then the work.
#include "cli/commands.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "brdf/models.h"
#include "brdf/angle_grid.h"
#include "cli/csv.h"
#include "cli/energy.h"
#include "base/errors.h"
#include "base/files.h"
#include "base/parse.h"
#include "scene/scene_file.h"
#include "lut/sin_tan_lut.h"
#include "platform/headless.h"
#include "studies/bench.h"
#include "studies/error_budget.h"
#include "render/eval_gl.h"
#include "render/image_io.h"
#include "render/labels.h"
#include "studies/lut_study.h"
#include "render/renderer.h"
#include "render/report.h"
#include "studies/stability.h"
#include "ui/demo.h"

namespace fs = std::filesystem;

namespace onlab {

namespace {

constexpr const char* kDefaultOut = "screenshots/render.png";

struct RenderArgs {
    std::string out = kDefaultOut, size = "1280x720", models, sigmas, light, rho, glsl_dir;
    std::string lut_size, difference, reference = "on-full", difference_scale = "0.1";
    std::string scene, report, max_error, error_table;
    bool labels = false;
};

struct WindowCliArgs {
    RenderArgs grid;
    std::string frames = "0", screenshot, resize, exit_after_reload;
    bool no_ui = false;
};

struct EvalArgs {
    std::string backend = "cpu", models, glsl_dir, lut_size = "512";
};

// --platform osmesa|egl: the headless GL platform of this run; ONLAB_PLATFORM's, or OSMesa, when
// not given. Every context of the run is made on it and handed to what draws or measures.
platform::HeadlessPlatform headless_platform(const std::string& name)
{
    return name.empty() ? platform::default_platform() : platform::parse_platform(name);
}

struct CompareArgs {
    std::string models, reference = "on-full", backend = "cpu", glsl_dir;
};

struct BenchArgs {
    std::string size = "1280x720", frames = "30", models, json, markdown, dispatch = "both",
                glsl_dir, samples = "4";
    bool scaling = false, lut_study = false;
    std::string error_table;
};

struct StabilityArgs {
    std::string models, json, markdown, glsl_dir;
};

struct LutArgs {
    std::string out = "lut.exr", size = "512";
    bool chapter = false;
};

fs::path glsl_dir_or_default(const std::string& given)
{
    return given.empty() ? default_glsl_dir() : fs::path(given);
}

// The grid options shared by render and window.
GridScene scene_from(const RenderArgs& a)
{
    GridScene scene;
    if (!a.scene.empty()) {
        for (const auto& [name, value] :
             {std::pair<const char*, const std::string*>{"--models", &a.models},
              {"--sigmas", &a.sigmas},
              {"--light", &a.light},
              {"--rho", &a.rho}})
            if (!value->empty())
                throw UsageError(std::string(name) + " with --scene: the scene file sets it");
        scene = load_scene(a.scene);
    }
    if (a.scene.empty())
        scene.rows_origin = a.models.empty() ? "the default rows" : "--models";
    if (!a.models.empty())
        scene.rows = parse_model_list(a.models);
    if (!a.sigmas.empty())
        scene.sigmas = parse_sigmas("--sigmas", a.sigmas);
    if (!a.light.empty())
        parse_light("--light", a.light, scene.light_theta_deg, scene.light_phi_deg);
    if (!a.rho.empty())
        scene.rho = glm::dvec3(parse_rho("--rho", a.rho));
    if (!a.lut_size.empty()) // else the scene file's, or the default
        scene.lut_size = parse_whole("--lut-size", a.lut_size, kMinLutSize, kMaxLutSize);
    scene.labels = scene.labels || a.labels;
    if (!a.difference.empty())
        scene.difference_rows =
            parse_indices("--difference", a.difference, int(scene.rows.size()), "row");
    scene.difference_reference = parse_model(a.reference);
    double scale = 0;
    if (!parse_finite(a.difference_scale, scale) || scale <= 0)
        throw UsageError("--difference-scale '" + a.difference_scale +
                         "': a positive number expected");
    scene.difference_scale = scale;
    if (!a.max_error.empty()) {
        double e = 0;
        if (!parse_finite(a.max_error, e) || e < 0)
            throw UsageError("--max-error '" + a.max_error +
                             "': a number >= 0 expected, in pi Lr/(rho E0)");
        const fs::path table =
            a.error_table.empty() ? default_error_table() : fs::path(a.error_table);
        apply_error_budget(scene, load_error_table(table), e, table.filename().string());
    }
    return scene;
}

int run_render(const RenderArgs& a, const std::string& platform_name)
{
    const platform::HeadlessPlatform platform_kind = headless_platform(platform_name);
    const Size size = parse_size("--size", a.size);
    const GridScene scene = scene_from(a);
    const fs::path out(a.out);
    if (a.out == kDefaultOut)
        fs::create_directories(out.parent_path());
    for_option("--out", [&] { check_image_extension(out); });
    check_writable(out); // before the work, not after it
    if (!a.report.empty())
        check_output_path(a.report);
    const ShaderLibrary library(glsl_dir_or_default(a.glsl_dir));

    platform::HeadlessContext context(platform_kind);
    Renderer renderer = for_option("--size", [&] { return Renderer(library, size.width, size.height); });
    RenderInfo info;
    Image image = renderer.render(scene, &info);
    if (scene.labels)
        draw_labels(image, scene);
    std::ostringstream rho;
    rho << scene.rho.y;
    std::string luts;
    for (const std::string& lut : info.luts)
        luts += (luts.empty() ? "" : " + ") + lut;
    write_image(image, out,
                {{"models", info.models},
                 {"sigmas", info.sigmas + " (facet slope standard deviation, radians)"},
                 {"light", info.light},
                 {"rho", rho.str()},
                 {"irradiance", "pi (a Lambert surface facing the light shows rho)"},
                 {"renderer", context.description()},
                 {"sphere_segments", std::to_string(info.sphere_segments)},
                 {"luts", luts.empty() ? "none" : luts}});
    if (!a.report.empty()) // after the image: a report never describes an image that failed
        write_text_file(a.report, render_report_json(info));
    std::fprintf(stderr, "onlab: wrote %s (%dx%d, %s)\n", out.string().c_str(), size.width,
                 size.height, info.renderer.c_str());
    return 0;
}

int run_window_command(const WindowCliArgs& a)
{
    WindowArgs w;
    w.scene = scene_from(a.grid);
    const Size size = parse_size("--size", a.grid.size);
    w.width = size.width;
    w.height = size.height;
    w.glsl_dir = a.grid.glsl_dir;
    w.report = a.grid.report;
    if (!w.report.empty())
        check_output_path(w.report);
    w.frames = a.frames == "0" ? 0 : parse_positive_int("--frames", a.frames, 10000000);
    w.screenshot = a.screenshot;
    if (!w.screenshot.empty() && w.frames == 0 && a.exit_after_reload.empty())
        throw UsageError("--screenshot needs --frames N (the frame to capture)");
    if (!w.screenshot.empty())
        for_option("--screenshot", [&] { check_image_extension(w.screenshot); });
    w.no_ui = a.no_ui;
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
    return run_window(w);
}

int run_eval(const EvalArgs& a, const std::string& platform_name)
{
    const platform::HeadlessPlatform platform_kind = headless_platform(platform_name);
    if (a.backend != "cpu" && a.backend != "gl")
        throw UsageError("--backend '" + a.backend + "': expected cpu or gl");
    const std::vector<Model> models = a.models.empty() ? all_models() : parse_model_list(a.models);
    const int lut_size = parse_whole("--lut-size", a.lut_size, kMinLutSize, kMaxLutSize);
    const std::vector<EvalRow> rows = read_eval_csv(std::cin, "stdin");

    std::vector<std::vector<double>> values(models.size(), std::vector<double>(rows.size()));
    if (a.backend == "cpu") {
        const glm::dvec3 n(0, 0, 1);
        for (size_t m = 0; m < models.size(); ++m)
            for (size_t k = 0; k < rows.size(); ++k)
                values[m][k] = evaluate(models[m], n, light_direction(rows[k].theta_i),
                                        view_direction(rows[k].theta_r, rows[k].phi), rows[k].sigma,
                                        rows[k].rho);
    } else {
        const ShaderLibrary library(glsl_dir_or_default(a.glsl_dir));
        platform::HeadlessContext context(platform_kind);
        const std::vector<EvalPoint> points = eval_points(rows);
        EvalOptions options;
        options.lut_size = lut_size;
        const GlEvaluator evaluator(library, models, options);
        const std::vector<std::vector<float>> gl_values = evaluator.evaluate(points);
        for (size_t m = 0; m < models.size(); ++m)
            for (size_t k = 0; k < rows.size(); ++k)
                values[m][k] = gl_values[m][k];
    }

    // Everything is formatted before anything is written: no partial output on error.
    std::string out = kEvalHeader;
    for (const Model& m : models)
        out += "," + m.name();
    out += '\n';
    for (size_t k = 0; k < rows.size(); ++k) {
        out += rows[k].text;
        for (size_t m = 0; m < models.size(); ++m)
            out += "," + csv_number(values[m][k]);
        out += '\n';
    }
    return write_stdout(out);
}

// Max and RMS of |model - reference| in pi Lr/(rho E0), over a region of the grid.
struct ErrorStats {
    double max = 0, sum_sq = 0;
    size_t count = 0, non_finite = 0;
    const Angles* worst = nullptr;
    void add(double model, double reference, const Angles& at)
    {
        if (!std::isfinite(model)) {
            ++non_finite;
            return;
        }
        const double e = std::abs(model - reference) * M_PI / at.rho;
        sum_sq += e * e;
        ++count;
        if (e >= max) {
            max = e;
            worst = &at;
        }
    }
    double rms() const { return count ? std::sqrt(sum_sq / count) : 0.0; }
};

int run_compare(const CompareArgs& a, const std::string& platform_name)
{
    const platform::HeadlessPlatform platform_kind = headless_platform(platform_name);
    if (a.backend != "cpu" && a.backend != "gl")
        throw UsageError("--backend '" + a.backend + "': expected cpu or gl");
    const std::vector<Model> models = a.models.empty() ? all_models() : parse_model_list(a.models);
    const Model reference = parse_model(a.reference);
    const std::vector<Angles> grid = dense_angle_grid();
    const std::vector<EvalPoint> points = eval_points(grid);

    std::vector<std::vector<double>> values(models.size(), std::vector<double>(grid.size()));
    if (a.backend == "cpu") {
        for (size_t m = 0; m < models.size(); ++m)
            for (size_t k = 0; k < grid.size(); ++k)
                values[m][k] = evaluate(models[m], {0, 0, 1}, points[k].l, points[k].v,
                                        grid[k].sigma, grid[k].rho);
    } else {
        const ShaderLibrary library(glsl_dir_or_default(a.glsl_dir));
        platform::HeadlessContext context(platform_kind);
        const auto gl_values = GlEvaluator(library, models).evaluate(points);
        for (size_t m = 0; m < models.size(); ++m)
            values[m].assign(gl_values[m].begin(), gl_values[m].end());
    }

    std::printf("Error against `%s` (C++ double) of each model (%s backend), in pi Lr/(rho E0), "
                "over %zu points: theta_i, theta_r in [0, 90] deg, phi in [0, 360] deg, "
                "sigma in [0, pi/2], rho 1 and 0.5. \"Away\" is both theta <= %.0f deg.\n\n",
                reference.name().c_str(), a.backend.c_str(), grid.size(), kGrazingDeg);
    std::printf("| model | max | at (theta_i, theta_r, phi deg; sigma) | RMS | max away | RMS away "
                "| non-finite |\n|---|---|---|---|---|---|---|\n");
    for (size_t m = 0; m < models.size(); ++m) {
        ErrorStats all, away;
        for (size_t k = 0; k < grid.size(); ++k) {
            const double ref = evaluate(reference, {0, 0, 1}, points[k].l, points[k].v,
                                        grid[k].sigma, grid[k].rho);
            all.add(values[m][k], ref, grid[k]);
            if (!near_grazing(grid[k]))
                away.add(values[m][k], ref, grid[k]);
        }
        char at[96] = "-";
        if (all.worst)
            std::snprintf(at, sizeof at, "%.2f, %.2f, %.0f; %.3g", all.worst->theta_i * 180 / M_PI,
                          all.worst->theta_r * 180 / M_PI, all.worst->phi * 180 / M_PI,
                          all.worst->sigma);
        std::printf("| %s | %.3g | %s | %.3g | %.3g | %.3g | %zu |\n", models[m].name().c_str(),
                    all.max, at, all.rms(), away.max, away.rms(), all.non_finite);
    }
    return 0;
}

int run_bench_command(const BenchArgs& a, const std::string& platform_name)
{
    const platform::HeadlessPlatform platform_kind = headless_platform(platform_name);
    BenchOptions o;
    const Size size = parse_size("--size", a.size);
    o.width = size.width;
    o.height = size.height;
    o.frames = parse_positive_int("--frames", a.frames, 100000);
    o.samples = parse_positive_int("--samples", a.samples, 16);
    o.models = a.models.empty() ? all_models() : parse_model_list(a.models);
    if (a.dispatch == "uniform")
        o.dispatch = Dispatch::uniform_switch;
    else if (a.dispatch == "both")
        o.also_uniform_switch = true;
    else if (a.dispatch != "per-model")
        throw UsageError("--dispatch '" + a.dispatch + "': expected per-model, uniform or both");
    for (const std::string& path : {a.json, a.markdown})
        if (!path.empty())
            check_output_path(path);
    const ShaderLibrary library(glsl_dir_or_default(a.glsl_dir));
    if (a.scaling && a.lut_study)
        throw UsageError("--scaling and --lut-study: one study a run");
    if (!a.error_table.empty()) {
        check_output_path(a.error_table);
        const platform::HeadlessContext context(platform_kind);
        write_text_file(a.error_table,
                        error_table_json(measure_error_table(context, library, o.frames)));
        std::fprintf(stderr, "onlab: wrote %s\n", a.error_table.c_str());
        return 0;
    }
    if (a.scaling || a.lut_study) {
        const platform::HeadlessContext context(platform_kind);
        const auto [markdown, json] = a.scaling
                                          ? run_scaling(context, library, o.frames, o.samples)
                                          : run_lut_study(context, library, o.frames);
        if (!a.json.empty())
            write_text_file(a.json, json);
        if (!a.markdown.empty())
            write_text_file(a.markdown, markdown);
        std::fwrite(markdown.data(), 1, markdown.size(), stdout);
        return 0;
    }
    const platform::HeadlessContext context(platform_kind);
    const BenchReport report = run_bench(context, library, o);
    const std::string markdown = bench_markdown(report);
    if (!a.json.empty())
        write_text_file(a.json, bench_json(report));
    if (!a.markdown.empty())
        write_text_file(a.markdown, markdown);
    std::fwrite(markdown.data(), 1, markdown.size(), stdout);
    return 0;
}

int run_stability(const StabilityArgs& a, const std::string& platform_name)
{
    const platform::HeadlessPlatform platform_kind = headless_platform(platform_name);
    const std::vector<Model> models = a.models.empty() ? all_models() : parse_model_list(a.models);
    for (const std::string& path : {a.json, a.markdown})
        if (!path.empty())
            check_output_path(path);
    const ShaderLibrary library(glsl_dir_or_default(a.glsl_dir));
    const platform::HeadlessContext context(platform_kind);
    const StabilityReport report = measure_stability(context, library, models);
    const std::string markdown = stability_markdown(report);
    if (!a.json.empty())
        write_text_file(a.json, stability_json(report));
    if (!a.markdown.empty())
        write_text_file(a.markdown, "# Numerical stability at the extremes\n\nGenerated by "
                                    "`build/onlab stability --markdown docs/stability.md`.\n\n" +
                                        markdown);
    if (a.json.empty() && a.markdown.empty())
        std::fwrite(markdown.data(), 1, markdown.size(), stdout);
    return 0;
}

int run_lut(const LutArgs& a)
{
    const int size = parse_whole("--size", a.size, kMinLutSize, kMaxLutSize);
    if (a.chapter && size != 512)
        std::fprintf(stderr, "onlab: note: the chapter's table is 512^2; writing %d^2 as asked\n",
                     size);
    const SinTanLut lut = a.chapter ? make_chapter_lut(size) : make_onlab_lut(size);
    std::string ext = fs::path(a.out).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".exr")
        throw UsageError("--out '" + a.out + "': a lookup table is written as .exr");
    write_float_exr(
        lut.size, lut.size, lut.texels, a.out,
        {{"lut", lut.description}, {"axes", "x = N.V, y = N.L (row 0 = first texel row)"}});
    std::fprintf(stderr, "onlab: wrote %s (%s)\n", a.out.c_str(), lut.description.c_str());
    return 0;
}

} // namespace

int run_cli(int argc, char** argv)
{
    CLI::App app{"onlab: a laboratory for the Oren-Nayar rough-diffuse reflectance model"};
    if (argc == 2 && std::string(argv[1]) == "--version") {
        // The version, and each headless backend with its renderer (or why it is unavailable).
        std::printf("onlab %s\n  glsl: %s\n  scenes: %s\n  error table: %s\n", ONLAB_VERSION,
                    default_glsl_dir().c_str(), default_scenes_dir().c_str(),
                    default_error_table().c_str());
        for (platform::HeadlessPlatform p :
             {platform::HeadlessPlatform::osmesa, platform::HeadlessPlatform::egl}) {
            try {
                platform::HeadlessContext context(p);
                std::printf("  %s\n", context.description().c_str());
            } catch (const std::exception& e) {
                std::printf("  %s: unavailable: %s\n", platform::platform_name(p), e.what());
            }
        }
        return 0;
    }
    app.add_flag("--version", "the version and the headless backends with their renderers");
    app.require_subcommand(1);
    // A later --size (say) overrides an earlier one, as in most tools: scripts append overrides.
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    const std::string model_help = "comma-separated models: " + join_names(all_models());

    const auto grid_options = [&](CLI::App* sub, RenderArgs& r) {
        sub->add_option("--size", r.size, "WIDTHxHEIGHT")->capture_default_str();
        sub->add_option("--models", r.models, "rows, " + model_help)
            ->default_str("lambert,on-full,on-simple,on-simple+lut");
        sub->add_option("--sigmas", r.sigmas, "columns: roughness sigma in radians")
            ->default_str("0,0.2,0.4,0.6,0.8,1");
        sub->add_option("--light", r.light,
                        "THETA_DEG,PHI_DEG: light direction from the view axis, and about it "
                        "counter-clockwise from screen right")
            ->default_str("45,135");
        sub->add_option("--rho", r.rho, "albedo in [0, 1]")->default_str("0.8");
        sub->add_option("--lut-size", r.lut_size, "texels a side of onlab's sin*tan table")
            ->default_str("512, or the scene's");
        sub->add_option("--glsl-dir", r.glsl_dir, "shader directory (default: beside the binary)");
        sub->add_option("--scene", r.scene,
                        "a scene file (JSON; see scenes/): instead of the grid options");
        sub->add_option("--report", r.report,
                        "write what was created (programs, textures, vertices, materials) as JSON");
        sub->add_option("--max-error", r.max_error,
                        "error budget in pi Lr/(rho E0): each material gets the cheapest model "
                        "whose measured error against on-full stays within it");
        sub->add_option(
            "--error-table", r.error_table,
            "the measured table for --max-error (default: docs/data/error-budget.json)");
        sub->add_option("--difference", r.difference,
                        "rows (0-based, comma-separated) shown as |model - reference| heat maps");
        sub->add_option("--reference", r.reference, "the difference view's reference model")
            ->capture_default_str();
        sub->add_option("--difference-scale", r.difference_scale,
                        "the heat map's top, in pi Lr/(rho E0)")
            ->capture_default_str();
    };
    RenderArgs r;
    CLI::App* render = app.add_subcommand("render", "render the sphere grid headless (OSMesa)");
    render->add_option("--out", r.out, "output image: .png (8-bit sRGB) or .exr (linear float)")
        ->capture_default_str();
    grid_options(render, r);
    render->add_flag("--labels", r.labels, "sigma above each column, the model beside each row");

    WindowCliArgs wa;
    CLI::App* window = app.add_subcommand(
        "window", "the live demo: the same grid in a GLFW window with controls (needs a display)");
    grid_options(window, wa.grid);
    window->add_option("--frames", wa.frames, "draw N frames, then exit (0: until closed)")
        ->capture_default_str();
    window->add_option("--screenshot", wa.screenshot,
                       "with --frames: write the window's framebuffer as PNG after the last frame");
    window->add_flag("--no-ui", wa.no_ui, "draw the grid only, no controls (what render draws)");
    window->add_option("--resize", wa.resize, "with --frames: resize to WxH half way (tests)");
    window->add_option("--exit-after-reload", wa.exit_after_reload,
                       "exit N frames after the first shader reload (tests)");
    window->footer(std::string("Keyboard and mouse:\n") + window_shortcuts());

    EvalArgs e;
    CLI::App* eval = app.add_subcommand(
        "eval", "evaluate models on CSV from stdin (theta_i,theta_r,phi,sigma,rho in radians)");
    eval->add_option("--backend", e.backend, "cpu (double reference) or gl (the GLSL in OSMesa)")
        ->capture_default_str();
    eval->add_option("--models", e.models, model_help + " (default: all)");
    eval->add_option("--lut-size", e.lut_size, "texels a side of onlab's sin*tan table")
        ->capture_default_str();
    eval->add_option("--glsl-dir", e.glsl_dir, "shader directory (default: beside the binary)");

    CompareArgs c;
    CLI::App* compare = app.add_subcommand(
        "compare", "tabulate each model's error against a reference over a dense angle grid");
    compare->add_option("--models", c.models, model_help + " (default: all)");
    compare->add_option("--reference", c.reference, "the model compared against, in double")
        ->capture_default_str();
    compare->add_option("--backend", c.backend, "cpu (C++ double) or gl (the GLSL in OSMesa)")
        ->capture_default_str();
    compare->add_option("--glsl-dir", c.glsl_dir, "shader directory (default: beside the binary)");

    BenchArgs b;
    CLI::App* bench = app.add_subcommand(
        "bench", "time and measure the error of every model, side by side, in one run");
    bench->add_option("--size", b.size, "WIDTHxHEIGHT of the benchmark frame")
        ->capture_default_str();
    bench->add_option("--frames", b.frames, "timed frames per model, after a warm-up")
        ->capture_default_str();
    bench->add_option("--models", b.models,
                      model_help + " (default: all; lambert and unlit always)");
    bench
        ->add_option("--dispatch", b.dispatch,
                     "per-model (one program per model) or uniform (the chapter's one program)")
        ->capture_default_str();
    bench->add_option("--samples", b.samples, "MSAA samples of the benchmark framebuffer")
        ->capture_default_str();
    bench->add_flag("--scaling", b.scaling,
                    "instead: frame time against resolution and sphere count (lambert, on-simple, "
                    "on-full)");
    bench->add_flag("--lut-study", b.lut_study,
                    "instead: on-simple+lut with tables of every size, format, domain, centring "
                    "and filter: error, memory, time");
    bench->add_option("--error-table", b.error_table,
                      "instead: measure the table that --max-error reads, and write it here");
    bench->add_option("--json", b.json, "write every figure as JSON");
    bench->add_option("--markdown", b.markdown, "write the table as Markdown");
    bench->add_option("--glsl-dir", b.glsl_dir, "shader directory (default: beside the binary)");

    StabilityArgs st;
    CLI::App* stability = app.add_subcommand(
        "stability", "report each model's error, NaN and negative counts in the extreme regions");
    stability->add_option("--models", st.models, model_help + " (default: all)");
    stability->add_option("--json", st.json, "write every figure as JSON");
    stability->add_option("--markdown", st.markdown, "write the report as Markdown");
    stability->add_option("--glsl-dir", st.glsl_dir,
                          "shader directory (default: beside the binary)");

    LutArgs l;
    CLI::App* lut = app.add_subcommand("lut", "write a sin*tan lookup table as EXR");
    lut->add_option("--out", l.out, "output .exr")->capture_default_str();
    lut->add_option("--size", l.size, "texels a side")->capture_default_str();
    lut->add_flag("--chapter", l.chapter, "the chapter's table instead of onlab's");

    AlbedoArgs al;
    CLI::App* albedo = app.add_subcommand(
        "albedo", "each model's directional albedo E(theta_i) as CSV, and the white furnace");
    albedo->add_option("--models", al.models, model_help)->default_str(default_albedo_models());
    albedo->add_option("--sigmas", al.sigmas, "roughness sigma in radians")->capture_default_str();
    albedo->add_option("--rho", al.rho, "albedo in [0, 1]")->capture_default_str();
    albedo->add_option("--angles", al.angles, "theta_i in radians, within [0, pi/2)")
        ->default_str("0 to 85 deg by 5, and 89 deg");
    albedo->add_option("--markdown", al.markdown, "write the white-furnace table as Markdown");

    TruthArgs tr;
    CLI::App* truth = app.add_subcommand(
        "truth", "simulate the paper's V-cavity surface (Monte Carlo) on eval's CSV from stdin");
    truth->add_option("--samples", tr.samples, "samples per row")->capture_default_str();
    truth->add_option("--seed", tr.seed, "random seed: the same seed gives the same bytes")
        ->capture_default_str();
    truth->add_option("--threads", tr.threads, "worker threads (default: every CPU)");
    truth->add_option("--slope-density", tr.density,
                      "solid-angle (the paper's integral: exp(-t^2/2s^2) sin t) or angle "
                      "(exp(-t^2/2s^2))")
        ->capture_default_str();
    truth->add_flag("--two-bounce", tr.two_bounce,
                    "also truth_2bounce,stderr_2bounce: at most one inter-reflection (the paper's "
                    "L1 + L2)");

    std::string platform_choice;
    for (CLI::App* sub : {render, eval, compare, stability, bench})
        sub->add_option("--platform", platform_choice,
                        "headless GL: osmesa (default, or $ONLAB_PLATFORM) or egl (surfaceless)");
    // CLI11 answers an unknown first word with "A subcommand is required": name it instead.
    if (argc > 1 && argv[1][0] != '-') {
        std::string known;
        bool found = false;
        for (const CLI::App* sub : {render, window, eval, compare, bench, stability, lut, albedo, truth}) {
            found = found || sub->get_name() == argv[1];
            known += (known.empty() ? "" : ", ") + sub->get_name();
        }
        if (!found)
            throw UsageError("unknown subcommand '" + printable(argv[1]) + "' (known: " + known + ")");
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& h) {
        return app.exit(h);
    } catch (const CLI::CallForAllHelp& h) {
        return app.exit(h);
    } catch (const CLI::CallForVersion& h) {
        return app.exit(h);
    } catch (const CLI::ParseError& p) {
        throw UsageError(p.what());
    }
    // An option given with an empty value is bad input, not "use the default".
    for (CLI::App* sub : app.get_subcommands())
        for (const CLI::Option* option : sub->get_options())
            if (option->count() > 0 && option->get_expected_min() > 0)
                for (const std::string& value : option->results())
                    if (value.empty())
                        throw UsageError(option->get_name() + " '': an empty value");
    if (render->parsed())
        return run_render(r, platform_choice);
    if (window->parsed())
        return run_window_command(wa);
    if (eval->parsed())
        return run_eval(e, platform_choice);
    if (compare->parsed())
        return run_compare(c, platform_choice);
    if (stability->parsed())
        return run_stability(st, platform_choice);
    if (bench->parsed())
        return run_bench_command(b, platform_choice);
    if (albedo->parsed())
        return run_albedo(al);
    if (truth->parsed())
        return run_truth(tr);
    return run_lut(l);
}

} // namespace onlab
