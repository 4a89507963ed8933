// The benchmark: interleaved timing, accuracy in the same run, compiled size.
#include "studies/bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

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
    char buf[96];
    std::snprintf(buf, sizeof buf, "theta_i=%.4g theta_r=%.4g phi=%.4g sigma=%.3g rho=%.2g",
                  a.theta_i, a.theta_r, a.phi, a.sigma, a.rho);
    return buf;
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
    report.samples = o.samples;
    report.dispatch = o.dispatch == Dispatch::per_model ? "per-model programs" : "uniform switch";
    if (o.also_uniform_switch)
        report.dispatch += ", and every model again through the uniform switch";
    for (const Model& m : models)
        report.rows.push_back({m, o.dispatch == Dispatch::uniform_switch});
    if (o.also_uniform_switch)
        for (const Model& m : models)
            report.rows.push_back({m, true});
    return report;
}

// Each row's shading above the unlit floor (row 0), where its frames show one: slower than the
// floor's frame beside it in enough of the repetitions that the floor's own noise cannot explain
// it. A difference of medians alone would print noise as a cost, negative ones included.
void shading_costs(BenchReport& report)
{
    const BenchRow& floor = report.rows[0];
    const double lambert_ms = report.rows[1].ms_median;
    for (size_t k = 0; k < report.rows.size(); ++k) {
        BenchRow& row = report.rows[k];
        row.ratio_to_lambert = row.ms_median / lambert_ms;
        row.shading_test = sign_test(row.ms, floor.ms);
        const double above = row.ms_median - floor.ms_median;
        if (k == 0)
            row.shading_ms = 0.0; // the floor itself
        else if (row.shading_test.slower_beyond_noise() && above > 0)
            row.shading_ms = above;
    }
    const std::optional<double> lambert = report.rows[1].shading_ms;
    for (BenchRow& row : report.rows)
        if (row.shading_ms && lambert)
            row.shading_ratio_to_lambert = *row.shading_ms / *lambert;
}

// Timing: the production path (4x MSAA, RGBA32F), the rows interleaved within every repetition:
// every model through the main design, then (also_uniform_switch) every model again through the
// uniform switch. Fills the rows' times and ratios.
void time_rows(const ShaderLibrary& library, const BenchOptions& o,
               const std::vector<GridScene>& scenes, BenchReport& report)
{
    Renderer renderer(library, o.width, o.height, {o.dispatch, o.samples, false});
    std::unique_ptr<Renderer> uniform;
    if (o.also_uniform_switch)
        uniform = std::make_unique<Renderer>(
            library, o.width, o.height, RenderOptions{Dispatch::uniform_switch, o.samples, false});
    std::vector<TimedDraw> items;
    for (const GridScene& scene : scenes)
        items.push_back({&renderer, &scene});
    if (uniform)
        for (const GridScene& scene : scenes)
            items.push_back({uniform.get(), &scene});
    const auto progress = [&](int done) {
        if (done % std::max(1, o.frames / 5) == 0 || done == o.frames)
            std::fprintf(stderr, "bench: timing, %d of %d repetitions of %zu models done\n", done,
                         o.frames, scenes.size());
    };
    const std::vector<std::vector<double>> ms =
        time_interleaved(items, o.frames, o.warmup, progress, &report.window);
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
                  BenchReport& report)
{
    const std::vector<Angles> grid = dense_angle_grid();
    const std::vector<EvalPoint> points = eval_points(grid);
    const auto values = GlEvaluator(library, models).evaluate(points);
    const Model on_full{ModelId::on_full};
    const glm::dvec3 n(0, 0, 1);
    const auto describe = [&](size_t k) { return angles_text(grid[k]); };
    for (size_t m = 0; m < models.size(); ++m) {
        ErrorAccumulator vs_full, vs_own;
        const Model own{models[m].id, false};
        for (size_t k = 0; k < grid.size(); ++k) {
            const EvalPoint& p = points[k];
            const double full = evaluate(on_full, n, p.l, p.v, grid[k].sigma, grid[k].rho);
            const double self = evaluate(own, n, p.l, p.v, grid[k].sigma, grid[k].rho);
            vs_full.add(error_or_infinity(values[m][k], full, grid[k].rho), k);
            vs_own.add(error_or_infinity(values[m][k], self, grid[k].rho), k);
        }
        report.rows[m].grid_vs_on_full = figures(vs_full, describe);
        report.rows[m].grid_vs_own = figures(vs_own, describe);
        std::fprintf(stderr, "bench: accuracy over the grid, %s (%zu of %zu)\n",
                     models[m].name().c_str(), m + 1, models.size());
    }
    for (size_t k = models.size(); k < report.rows.size(); ++k) {
        report.rows[k].grid_vs_on_full = report.rows[k - models.size()].grid_vs_on_full;
        report.rows[k].grid_vs_own = report.rows[k - models.size()].grid_vs_own;
    }
}

// Accuracy over the benchmark frame's pixels, single-sampled so that each pixel is one shading,
// against the reference at the very normal and sigma it was shaded with; for the main design
// only. Then the SPIR-V size of every row's program.
void measure_frame(const ShaderLibrary& library, const BenchOptions& o,
                   const std::vector<Model>& models, const std::vector<GridScene>& scenes,
                   BenchReport& report)
{
    Renderer probe(library, o.width, o.height, {o.dispatch, 1, true});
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
        for (size_t pixel = 0; pixel < size_t(o.width) * o.height; ++pixel) {
            const float* in = input_at(pixel);
            if (in[0] == 0 && in[1] == 0 && in[2] == 0)
                continue; // background
            const glm::dvec3 normal(in[0], in[1], in[2]);
            const double sigma = in[3];
            const double value = color.rgb[pixel * 3] / M_PI;
            const double full = evaluate(on_full, normal, light, {0, 0, 1}, sigma, rho);
            const double self = evaluate(own, normal, light, {0, 0, 1}, sigma, rho);
            vs_full.add(error_or_infinity(value, full, rho), pixel);
            vs_own.add(error_or_infinity(value, self, rho), pixel);
        }
        const auto describe = [&](size_t pixel) {
            const float* in = input_at(pixel);
            char buf[96];
            std::snprintf(buf, sizeof buf, "pixel (%d, %d), n=(%.3f, %.3f, %.3f), sigma=%.2g",
                          int(pixel % o.width), int(pixel / o.width), in[0], in[1], in[2], in[3]);
            return std::string(buf);
        };
        report.rows[m].frame_vs_on_full = figures(vs_full, describe);
        report.rows[m].frame_vs_own = figures(vs_own, describe);
        report.rows[m].instructions = spirv_instruction_count(library, models[m]);
        if (o.also_uniform_switch)
            report.rows[models.size() + m].instructions =
                spirv_instruction_count(library, models[m], /*uniform_switch=*/true);
        std::fprintf(stderr, "bench: accuracy over the frame and SPIR-V size, %s (%zu of %zu)\n",
                     models[m].name().c_str(), m + 1, models.size());
    }
}

} // namespace

BenchReport run_bench(const platform::HeadlessContext& context, const ShaderLibrary& library,
                      const BenchOptions& o)
{
    const std::vector<Model> models = bench_models(o);
    BenchReport report = report_header(context, o, models);
    std::vector<GridScene> scenes;
    for (const Model& m : models)
        scenes.push_back(bench_scene(m));
    time_rows(library, o, scenes, report);
    if (o.timing_only)
        return report;
    measure_grid(library, models, report);
    measure_frame(library, o, models, scenes, report);
    return report;
}

namespace {

// What a table cell holds in place of a figure the frames cannot show, or one never measured.
constexpr const char* kNotMeasurable = "not measurable at this size";
constexpr const char* kNotMeasured = "-";

std::string number(double value, const char* format)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

std::string shading_cell(const std::optional<double>& ms)
{
    return ms ? number(*ms, "%.2f") : kNotMeasurable;
}

// The cells of an error figure: its max, and its RMS if asked.
std::string error_cells(const std::optional<ErrorFigures>& e, bool with_rms)
{
    if (!e)
        return with_rms ? std::string(kNotMeasured) + " | " + kNotMeasured : kNotMeasured;
    return number(e->max, "%.3g") + (with_rms ? " | " + number(e->rms, "%.3g") : "");
}

std::string markdown_row(const BenchRow& row)
{
    return "| " + row.model.name() + (row.uniform_switch ? " [uniform switch]" : "") + " | " +
           number(row.ms_median, "%.2f") + " | " + number(row.ms_min, "%.2f") + " | " +
           number(row.ms_max, "%.2f") + " | " + number(row.ratio_to_lambert, "%.2f") + " | " +
           shading_cell(row.shading_ms) + " | " + shading_cell(row.shading_ratio_to_lambert) +
           " | " + error_cells(row.grid_vs_on_full, true) + " | " +
           error_cells(row.grid_vs_own, true) + " | " + error_cells(row.frame_vs_on_full, true) +
           " | " + error_cells(row.frame_vs_own, false) + " | " +
           (row.instructions ? std::to_string(*row.instructions) : kNotMeasured) + " |\n";
}

} // namespace

std::string bench_markdown(const BenchReport& r)
{
    std::ostringstream s;
    s << "Renderer: " << r.renderer << "; " << r.cpus
      << " CPUs; LP_NUM_THREADS=" << (r.lp_num_threads.empty() ? "(default)" : r.lp_num_threads)
      << "; " << r.width << "x" << r.height << ", 24 spheres of one model, " << r.samples
      << "x MSAA RGBA32F; " << r.frames << " timed frames per model, interleaved, after "
      << r.warmup << " warm-up frames; " << r.dispatch << "; "
      << number(r.window.page_faults_per_frame, "%.0f") << " page faults per timed frame.\n\n"
      << "Errors in pi Lr/(rho E0): against the double `on-full` and against the model's own "
         "double reference (isolates float and table error), over the dense angle grid (371 800 "
         "points, grazing included) and over the benchmark frame's pixels.\n\n"
      << "\"shading ms\" is the median above the `unlit` floor (a constant colour through the same "
         "geometry and framebuffer): the model's own cost. \""
      << kNotMeasurable
      << "\": the model's frames were not slower than the floor's beside them often enough to "
         "tell its shading from the floor's frame-to-frame noise (sign test over the interleaved "
         "pairs at the 5% level; fewer than 6 frames can never show it): more frames or a larger "
         "size may. \""
      << kNotMeasured << "\": not measured (the frame pass reads back the main design only).\n\n"
      << "| model | ms median | min | max | x lambert | shading ms | shading x lambert | grid vs "
         "on-full max | RMS | grid vs own max | RMS | frame vs on-full max | RMS | frame vs own "
         "max | SPIR-V instructions |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BenchRow& row : r.rows)
        s << markdown_row(row);
    s << "\nWorst inputs (grid, against on-full):\n\n";
    for (const BenchRow& row : r.rows)
        if (!row.uniform_switch && row.grid_vs_on_full)
            s << "- " << row.model.name() << ": " << row.grid_vs_on_full->worst << "\n";
    return s.str();
}

std::string bench_json(const BenchReport& r)
{
    using json = nlohmann::ordered_json;
    // null where not measured (or, for a shading figure, not measurable)
    const auto figures = [](const std::optional<ErrorFigures>& e) {
        return e ? json{{"max", e->max}, {"rms", e->rms}, {"worst", e->worst}, {"count", e->count}}
                 : json();
    };
    const auto value = [](const auto& v) { return v ? json(*v) : json(); };
    const auto max = [](const std::optional<ErrorFigures>& e) { return e ? json(e->max) : json(); };
    const auto rms = [](const std::optional<ErrorFigures>& e) { return e ? json(e->rms) : json(); };
    json models = json::array();
    for (const BenchRow& row : r.rows) {
        const SignTest& t = row.shading_test;
        models.push_back(
            {{"name", row.model.name()},
             {"dispatch", row.uniform_switch ? "uniform switch" : "per-model program"},
             {"ms_median", row.ms_median},
             {"ms_min", row.ms_min},
             {"ms_max", row.ms_max},
             {"ratio_to_lambert", row.ratio_to_lambert},
             {"shading_ms", value(row.shading_ms)},
             {"shading_ratio_to_lambert", value(row.shading_ratio_to_lambert)},
             {"shading_test", {{"slower", t.slower}, {"frames", t.frames}, {"p", t.p}}},
             {"err_vs_on_full_max", max(row.grid_vs_on_full)},
             {"err_vs_on_full_rms", rms(row.grid_vs_on_full)},
             {"err_vs_own_max", max(row.grid_vs_own)},
             {"err_vs_own_rms", rms(row.grid_vs_own)},
             {"instructions", value(row.instructions)},
             {"grid_vs_on_full", figures(row.grid_vs_on_full)},
             {"grid_vs_own", figures(row.grid_vs_own)},
             {"frame_vs_on_full", figures(row.frame_vs_on_full)},
             {"frame_vs_own", figures(row.frame_vs_own)},
             {"ms", row.ms}});
    }
    return json{{"renderer", r.renderer},
                {"cpus", r.cpus},
                {"lp_num_threads", r.lp_num_threads.empty() ? json() : json(r.lp_num_threads)},
                {"size", {r.width, r.height}},
                {"frames", r.frames},
                {"warmup", r.warmup},
                {"samples", r.samples},
                {"dispatch", r.dispatch},
                {"page_faults_per_frame", r.window.page_faults_per_frame},
                {"units", "pi Lr/(rho E0)"},
                {"models", models}}
               .dump(2) +
           "\n";
}

} // namespace onlab
