// The benchmark: interleaved timing, accuracy in the same run, compiled size.
#include "studies/bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "base/format.h"
#include "base/numbers.h"
#include "base/parse.h"
#include "base/stats.h"
#include "brdf/angle_grid.h"
#include "brdf/error_units.h"
#include "platform/headless.h"
#include "render/eval_gl.h"
#include "studies/spirv.h"

namespace onlab {

namespace {

// The accumulated errors as the report shows them, the worst case described by `describe`.
template <typename Describe> ErrorFigures figures(const ErrorAccumulator& errors, Describe describe)
{
    return {errors.max, errors.rms(), errors.count ? describe(errors.worst) : std::string(),
            errors.count + errors.non_finite};
}

// A value's error, or INFINITY for a non-finite value, which must show in the max.
double error_or_infinity(double value, double reference, double rho)
{
    return std::isfinite(value) ? error_units(value, reference, rho) : INFINITY;
}

std::string angles_text(const Angles& a)
{
    return format_text("theta_i=%.4g theta_r=%.4g phi=%.4g sigma=%.3g rho=%.2g", a.theta_i,
                       a.theta_r, a.phi, a.sigma, a.rho);
}

// unlit and lambert first (the floor and the unit of the ratios), then the models asked for.
std::vector<Model> bench_models(const BenchOptions& o)
{
    std::vector<Model> models = {{ModelId::unlit}, {ModelId::lambert}};
    for (const Model& m : o.models)
        if (std::find(models.begin(), models.end(), m) == models.end())
            models.push_back(m);
    return models;
}

// The report's description of the run, and one row per model and design.
BenchReport report_header(const platform::HeadlessContext& context, const BenchOptions& o,
                          const std::vector<Model>& models)
{
    BenchReport report;
    report.renderer = context.description();
    report.cpus = static_cast<int>(std::thread::hardware_concurrency());
    const char* threads = std::getenv("LP_NUM_THREADS");
    report.lp_num_threads = threads ? threads : "";
    report.width = o.width;
    report.height = o.height;
    report.frames = o.frames;
    report.warmup = o.warmup;
    report.grid_rows = o.rows;
    report.grid_columns = o.columns;
    report.samples = o.samples;
    report.dispatch = o.dispatch == Dispatch::per_model ? "per-model programs" : "uniform switch";
    if (o.also_uniform_switch)
        report.dispatch += ", and every model again through the uniform switch";
    report.geometry = geometry_name(o.geometry, o.samples, o.color_format);
    if (o.also_mesh)
        report.geometry += "; and every model again through the " +
                           geometry_name(Geometry::mesh, o.samples, GL_RGBA32F) +
                           " (per-model programs)";
    for (const Model& m : models)
        report.rows.push_back({m, o.dispatch == Dispatch::uniform_switch, o.geometry});
    if (o.also_uniform_switch)
        for (const Model& m : models)
            report.rows.push_back({m, true, o.geometry});
    if (o.also_mesh)
        for (const Model& m : models)
            report.rows.push_back({m, false, Geometry::mesh});
    return report;
}

// The first row of the block that holds row k: its floor (unlit) and, one after, its lambert.
// The uniform switch is measured against the main design's; the compared mesh against its own.
size_t block_start(const BenchReport& report, size_t k)
{
    if (report.rows[k].geometry == report.rows[0].geometry)
        return 0;
    size_t start = k;
    while (start > 0 && report.rows[start - 1].geometry == report.rows[k].geometry)
        --start;
    return start;
}

// Each row's shading above the unlit floor (row 0), where its frames show one: slower than the
// floor's frame beside it in enough of the repetitions that the floor's own noise cannot explain
// it. A difference of medians alone would print noise as a cost, negative ones included.
void shading_costs(BenchReport& report)
{
    for (size_t k = 0; k < report.rows.size(); ++k) {
        const size_t start = block_start(report, k);
        const BenchRow& floor = report.rows[start];
        BenchRow& row = report.rows[k];
        row.ratio_to_lambert = row.ms_median / report.rows[start + 1].ms_median;
        row.shading_test = sign_test(row.ms, floor.ms);
        const double above = row.ms_median - floor.ms_median;
        if (k == start)
            row.shading_ms = 0.0; // the floor itself
        else if (row.shading_test.slower_beyond_noise() && above > 0)
            row.shading_ms = above;
    }
    for (size_t k = 0; k < report.rows.size(); ++k) {
        BenchRow& row = report.rows[k];
        const std::optional<double> lambert = report.rows[block_start(report, k) + 1].shading_ms;
        if (row.shading_ms && lambert)
            row.shading_ratio_to_lambert = *row.shading_ms / *lambert;
        for (const BenchRow& other : report.rows)
            row.against.push_back(sign_test(row.ms, other.ms));
    }
}

RenderOptions render_options(const UserLimits& limits, Dispatch dispatch, int samples,
                             bool with_inputs, Geometry geometry, GLenum color_format = GL_RGBA32F)
{
    RenderOptions r{dispatch, samples, with_inputs};
    r.user_limits = limits;
    r.geometry = geometry;
    r.color_format = color_format;
    return r;
}

// Timing: the production path, the rows interleaved within every repetition: every model through
// the main design, then (also_uniform_switch) every model again through the uniform switch, then
// (also_mesh) every model again through the mesh geometry. Fills the rows' times and ratios.
void time_rows(const ShaderLibrary& library, const BenchOptions& o,
               const std::vector<GridScene>& scenes, BenchReport& report)
{
    std::vector<std::unique_ptr<Renderer>> renderers;
    const auto add = [&](Dispatch dispatch, Geometry geometry) {
        renderers.push_back(std::make_unique<Renderer>(
            library, o.width, o.height,
            render_options(o.user_limits, dispatch, o.samples, false, geometry, o.color_format)));
    };
    add(o.dispatch, o.geometry);
    if (o.also_uniform_switch)
        add(Dispatch::uniform_switch, o.geometry);
    if (o.also_mesh)
        add(o.dispatch, Geometry::mesh);
    std::vector<TimedDraw> items;
    for (const auto& renderer : renderers)
        for (const GridScene& scene : scenes)
            items.push_back({renderer.get(), &scene});
    const auto progress = [&](int done) {
        if (done % std::max(1, o.frames / 5) == 0 || done == o.frames)
            std::fprintf(stderr, "bench: timing, %d of %d repetitions of %zu models done\n", done,
                         o.frames, scenes.size());
    };
    const std::vector<std::vector<double>> ms =
        time_interleaved(items, o.frames, o.warmup, progress, &report.window);
    RenderInfo info; // after the timing: its draw is none of the timed frames
    renderers.front()->draw(scenes.front(), &info);
    report.drawn = info.geometry;
    report.primitive = info.primitive;
    for (size_t k = 0; k < report.rows.size(); ++k) {
        BenchRow& row = report.rows[k];
        row.ms = ms[k];
        row.ms_median = median(row.ms);
        row.ms_min = *std::min_element(row.ms.begin(), row.ms.end());
        row.ms_max = *std::max_element(row.ms.begin(), row.ms.end());
    }
    shading_costs(report);
}

// Accuracy over the dense grid, through the GLSL. The grid figures come from eval.frag, which
// dispatches by uniform: they hold for both designs, and are copied to the uniform-switch rows.
void measure_grid(const ShaderLibrary& library, const std::vector<Model>& models,
                  const BenchOptions& o, BenchReport& report)
{
    const std::vector<Angles> grid = dense_angle_grid();
    const std::vector<EvalPoint> points = eval_points(grid);
    EvalOptions eval;
    eval.user_params = o.user_params;
    eval.user_limits = o.user_limits;
    const auto values = GlEvaluator(library, models, eval).evaluate(points);
    const Model on_full{ModelId::on_full};
    const glm::dvec3 n(0, 0, 1);
    const auto describe = [&](size_t k) { return angles_text(grid[k]); };
    for (size_t m = 0; m < models.size(); ++m) {
        ErrorAccumulator vs_full, vs_own;
        const Model own{models[m].id, false};
        const bool user = models[m].is_user(); // no double reference of its own
        for (size_t k = 0; k < grid.size(); ++k) {
            const EvalPoint& p = points[k];
            // The evaluator keeps a user's negative values; the frame shows them clamped at 0,
            // as the built-ins are (sphere.frag), and so are they measured here.
            const float value = user ? clamp_nonnegative(values[m][k]) : values[m][k];
            const double full = evaluate(on_full, n, p.l, p.v, grid[k].sigma, grid[k].rho);
            vs_full.add(error_or_infinity(value, full, grid[k].rho), k);
            if (!user)
                vs_own.add(error_or_infinity(value,
                                             evaluate(own, n, p.l, p.v, grid[k].sigma, grid[k].rho),
                                             grid[k].rho),
                           k);
        }
        report.rows[m].grid_vs_on_full = figures(vs_full, describe);
        if (!user)
            report.rows[m].grid_vs_own = figures(vs_own, describe);
        std::fprintf(stderr, "bench: accuracy over the grid, %s (%zu of %zu)\n",
                     models[m].name().c_str(), m + 1, models.size());
    }
    for (size_t k = models.size(); k < report.rows.size(); ++k) {
        report.rows[k].grid_vs_on_full = report.rows[k - models.size()].grid_vs_on_full;
        report.rows[k].grid_vs_own = report.rows[k - models.size()].grid_vs_own;
    }
}

// The loaded shader of a user model that `renderer` has drawn, or nullptr for a built-in one.
const UserShader* user_shader_of(const Renderer& renderer, const Model& model)
{
    for (const UserShader& u : renderer.user_shaders())
        if (model.is_user() && u.path == model.user_file)
            return &u;
    return nullptr;
}

// Accuracy over the benchmark frame's pixels, single-sampled so that each pixel is one shading,
// against the reference at the very normal and sigma it was shaded with; for the main design
// only. Then the SPIR-V size of every row's program.
void measure_frame(const ShaderLibrary& library, const BenchOptions& o,
                   const std::vector<Model>& models, const std::vector<GridScene>& scenes,
                   BenchReport& report)
{
    Renderer probe(library, o.width, o.height,
                   render_options(o.user_limits, o.dispatch, 1, true, o.geometry));
    const glm::dvec3 light = grid_light_direction(scenes[0]);
    const Model on_full{ModelId::on_full};
    for (size_t m = 0; m < models.size(); ++m) {
        probe.draw(scenes[m]);
        const Image color = probe.read_color();
        const std::vector<float> inputs = probe.read_inputs();
        // The inputs target is bottom-up, the colour image top-down.
        const auto input_at = [&](size_t pixel) {
            const size_t x = pixel % o.width, y = pixel / o.width;
            return &inputs[((o.height - 1 - y) * o.width + x) * 4];
        };
        const double rho = scenes[m].rho.y;
        ErrorAccumulator vs_full, vs_own;
        const Model own{models[m].id, false};
        const bool user = models[m].is_user();
        for (size_t pixel = 0; pixel < size_t(o.width) * o.height; ++pixel) {
            const float* in = input_at(pixel);
            if (in[0] == 0 && in[1] == 0 && in[2] == 0)
                continue; // background
            const glm::dvec3 normal(in[0], in[1], in[2]);
            const double sigma = in[3];
            const double value = color.rgb[pixel * 3] / kPi;
            const double full = evaluate(on_full, normal, light, {0, 0, 1}, sigma, rho);
            vs_full.add(error_or_infinity(value, full, rho), pixel);
            if (!user)
                vs_own.add(error_or_infinity(
                               value, evaluate(own, normal, light, {0, 0, 1}, sigma, rho), rho),
                           pixel);
        }
        const auto describe = [&](size_t pixel) {
            const float* in = input_at(pixel);
            return format_text("pixel (%d, %d), n=(%.3f, %.3f, %.3f), sigma=%.2g",
                               int(pixel % o.width), int(pixel / o.width), in[0], in[1], in[2],
                               in[3]);
        };
        report.rows[m].frame_vs_on_full = figures(vs_full, describe);
        if (!user)
            report.rows[m].frame_vs_own = figures(vs_own, describe);
        // A user model's program is its own in either design (the switch holds no user code).
        const UserShader* shader = user_shader_of(probe, models[m]);
        report.rows[m].instructions = spirv_instruction_count(library, models[m], false, shader);
        if (o.also_uniform_switch)
            report.rows[models.size() + m].instructions =
                shader ? report.rows[m].instructions
                       : spirv_instruction_count(library, models[m], /*uniform_switch=*/true);
        std::fprintf(stderr, "bench: accuracy over the frame and SPIR-V size, %s (%zu of %zu)\n",
                     models[m].name().c_str(), m + 1, models.size());
    }
}

// Every main-dispatch row's frame, as the timed renderer draws it, against the 16x-supersampled
// CPU reference of the same scene: the image quality each geometry buys with its time.
void measure_quality(const ShaderLibrary& library, const BenchOptions& o,
                     const std::vector<GridScene>& scenes, BenchReport& report)
{
    std::map<Geometry, std::unique_ptr<Renderer>> renderers;
    const glm::dvec3 light = grid_light_direction(scenes[0]);
    for (size_t k = 0; k < report.rows.size(); ++k) {
        BenchRow& row = report.rows[k];
        if (row.uniform_switch || row.model.is_user()) // a user model: no CPU frame to compare
            continue;
        auto& renderer = renderers[row.geometry];
        if (!renderer)
            renderer = std::make_unique<Renderer>(library, o.width, o.height,
                                                  render_options(o.user_limits, Dispatch::per_model,
                                                                 o.samples, false, row.geometry,
                                                                 o.color_format));
        const GridScene& scene = scenes[k - block_start(report, k)];
        const std::vector<SphereDraw> draws = scene_draws(scene, {o.width, o.height});
        const Image reference = supersampled_reference(draws, light, o.width, o.height);
        row.vs_supersampled = image_error(renderer->render(scene), reference, draws);
        std::fprintf(stderr, "bench: quality against the 16x supersampled frame, %s (%s)\n",
                     row.model.name().c_str(),
                     row.geometry == Geometry::impostor ? "impostor" : "mesh");
    }
}

} // namespace

BenchReport run_bench(const platform::HeadlessContext& context, const ShaderLibrary& library,
                      const BenchOptions& o)
{
    const std::vector<Model> models = bench_models(o);
    BenchReport report = report_header(context, o, models);
    std::vector<GridScene> scenes;
    for (const Model& m : models) {
        scenes.push_back(bench_scene(m, o.rows, o.columns));
        scenes.back().user_params = o.user_params;
    }
    time_rows(library, o, scenes, report);
    if (o.timing_only)
        return report;
    measure_grid(library, models, o, report);
    measure_frame(library, o, models, scenes, report);
    measure_quality(library, o, scenes, report);
    return report;
}

std::string geometry_name(Geometry g, int samples, GLenum color_format)
{
    return g == Geometry::impostor
               ? std::string("impostor points (instanced, analytic coverage, 1 sample ") +
                     (color_format == GL_RGBA16F ? "RGBA16F" : "RGBA32F") +
                     ", quads where wider than a point, tiles where the grid's cells are at "
                     "most " +
                     format_number(RenderOptions{}.tile_cell_px) + " px)"
               : "tessellated mesh (one draw per sphere, " + std::to_string(samples) +
                     "x MSAA RGBA32F)";
}

} // namespace onlab
