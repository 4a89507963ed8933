// The LUT study: 80 tables (mapping x size x format x filter), each measured for error over the
// dense grid and timed in the benchmark frame; then the full model's forms (lut_study_full.cpp).
#include "studies/lut_study.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/files.h"
#include "base/stats.h"
#include "brdf/angle_grid.h"
#include "brdf/error_units.h"
#include "brdf/models.h"
#include "lut/sin_tan_lut.h"
#include "platform/headless.h"
#include "render/eval_gl.h"
#include "render/renderer.h"
#include "scene/frame_plan.h"
#include "studies/lut_study_full.h"
#include "studies/timing.h"

namespace onlab {

namespace {

using json = nlohmann::ordered_json;

// One table: onlab's sin*tan sampler reading it, the layout's shader where it is not onlab's.
struct Variant {
    TableSpec table;
    ErrorAccumulator away, grazing; // see near_grazing
    std::vector<double> ms;

    LutMapping mapping() const { return table.mapping; }
    const char* filter_name() const { return table.nearest ? "nearest" : "linear"; }
};

std::vector<Variant> all_variants()
{
    std::vector<Variant> variants;
    for (LutMapping mapping : {LutMapping::sqrt_centred, LutMapping::cos_centred,
                               LutMapping::chapter_offset, LutMapping::chapter_centred})
        for (int size : {64, 128, 256, 512, 1024})
            for (TexelFormat format : {TexelFormat::r32f, TexelFormat::r16f})
                for (bool nearest : {false, true})
                    variants.push_back({{TableSpec::Kind::sin_tan, mapping, size, format, nearest,
                                         "u_sin_tan_lut"}});
    return variants;
}

// The shaders a layout is sampled with: glsl/ for onlab's own, else glsl/ with the layout's
// sin_tan_coords.glsl from the study's folder in place of the product's.
ShaderLibrary variant_library(const ShaderLibrary& library, LutMapping mapping)
{
    if (mapping == LutMapping::sqrt_centred)
        return library;
    return ShaderLibrary(
        library.root(),
        lut_study_shaders(mapping == LutMapping::cos_centred ? "cos_centred" : "cos_signed"));
}

// What the tables are measured against, in the same run: lambert's and the exact on-simple's
// frame times, and the exact on-simple's own error (float rounding only).
struct Baselines {
    std::vector<double> lambert_ms, exact_ms;
    ErrorAccumulator exact_away, exact_grazing;
};

// Errors over the dense grid against `reference`, split at near_grazing; a non-finite value
// counts as an infinite error, so that it shows in the max.
void add_errors(const std::vector<float>& values, const std::vector<double>& reference,
                const std::vector<Angles>& grid, ErrorAccumulator& away, ErrorAccumulator& grazing)
{
    for (size_t k = 0; k < grid.size(); ++k) {
        const double e =
            std::isfinite(values[k]) ? error_units(values[k], reference[k], grid[k].rho) : INFINITY;
        (near_grazing(grid[k]) ? grazing : away).add(e, k);
    }
}

// Every table's error, and the exact on-simple's, through the GLSL against the double on-simple.
void measure_errors(const ShaderLibrary& library, const Model& lut_model,
                    std::vector<Variant>& variants, Baselines& base)
{
    const std::vector<Angles> grid = dense_angle_grid();
    const std::vector<EvalPoint> points = eval_points(grid);
    const Model exact{ModelId::on_simple};
    std::vector<double> reference;
    for (const EvalPoint& p : points)
        reference.push_back(evaluate(exact, {0, 0, 1}, p.l, p.v, p.sigma, p.rho));
    add_errors(GlEvaluator(library, {exact}).evaluate(points)[0], reference, grid, base.exact_away,
               base.exact_grazing);
    for (size_t i = 0; i < variants.size(); ++i) {
        Variant& v = variants[i];
        EvalOptions options;
        options.tables = {v.table};
        const auto values = GlEvaluator(variant_library(library, v.mapping()), {lut_model}, options)
                                .evaluate(points);
        add_errors(values[0], reference, grid, v.away, v.grazing);
        if ((i + 1) % 10 == 0)
            std::fprintf(stderr, "bench --lut-study: error of %zu of %zu tables done\n", i + 1,
                         variants.size());
    }
}

// Time: the benchmark frame (1280x720, single-sampled so that less fixed cost surrounds the
// lookup) with each table, interleaved with lambert and the exact on-simple.
void time_variants(const ShaderLibrary& library, const Model& lut_model, int frames,
                   std::vector<Variant>& variants, Baselines& base)
{
    const GridScene scene = bench_scene(lut_model), exact = bench_scene(parse_model("on-simple")),
                    lambert = bench_scene(parse_model("lambert"));
    Renderer exact_renderer(library, 1280, 720, {Dispatch::per_model, 1, false});
    std::vector<std::unique_ptr<Renderer>> renderers;
    std::vector<TimedDraw> items = {{&exact_renderer, &exact}, {&exact_renderer, &lambert}};
    for (const Variant& v : variants) {
        renderers.push_back(
            std::make_unique<Renderer>(variant_library(library, v.mapping()), 1280, 720,
                                       RenderOptions{Dispatch::per_model, 1, false}));
        items.push_back({renderers.back().get(), &scene, {v.table}});
    }
    const auto progress = [&](int done) {
        std::fprintf(stderr, "bench --lut-study: timing, %d of %d repetitions done\n", done,
                     frames);
    };
    std::vector<std::vector<double>> ms = time_interleaved(items, frames, kWarmupFrames, progress);
    base.exact_ms = std::move(ms[0]);
    base.lambert_ms = std::move(ms[1]);
    for (size_t i = 0; i < variants.size(); ++i)
        variants[i].ms = std::move(ms[2 + i]);
}

std::pair<std::string, std::string> lut_report(const platform::HeadlessContext& context, int frames,
                                               const Baselines& base,
                                               const std::vector<Variant>& variants)
{
    const double lambert_ms = median(base.lambert_ms), exact_ms = median(base.exact_ms);
    std::ostringstream md;
    char buf[320];
    std::snprintf(buf, sizeof buf, "%.3g away, %.3g at grazing", base.exact_away.max,
                  base.exact_grazing.max);
    md << "`on-simple+lut` with each table against the double `on-simple`, in pi Lr/(rho E0), over "
          "the dense angle grid (away: both theta <= 80 deg). Time: the benchmark frame, 1280x720, "
          "single-sampled RGBA32F, 24 spheres, median of "
       << frames << " interleaved frames; " << context.description() << ".\n\n"
       << "Baselines in the same run: `lambert` " << lambert_ms
       << " ms; the exact trig-free `on-simple` " << exact_ms
       << " ms (its error, float rounding only: " << buf << ").\n\n"
       << "| mapping | size | format | filter | bytes | max away | RMS away | max grazing | ms | "
          "x on-simple |\n|---|---|---|---|---|---|---|---|---|---|\n";
    json rows = json::array();
    for (const Variant& v : variants) {
        const double ms = median(v.ms);
        std::snprintf(
            buf, sizeof buf, "| %s | %d | %s | %s | %zu | %.3g | %.3g | %.3g | %.2f | %.2f |\n",
            mapping_name(v.mapping()), v.table.size, format_name(v.table.format), v.filter_name(),
            v.table.bytes(), v.away.max, v.away.rms(), v.grazing.max, ms, ms / exact_ms);
        md << buf;
        rows.push_back({{"mapping", mapping_name(v.mapping())},
                        {"size", v.table.size},
                        {"format", format_name(v.table.format)},
                        {"filter", v.filter_name()},
                        {"bytes", v.table.bytes()},
                        {"err_away_max", v.away.max},
                        {"err_away_rms", v.away.rms()},
                        {"err_grazing_max", v.grazing.max},
                        {"ms_median", ms},
                        {"ratio_to_on_simple", ms / exact_ms},
                        {"ms", v.ms}});
    }
    const json out{{"renderer", context.description()},
                   {"frames", frames},
                   {"lambert_ms", lambert_ms},
                   {"on_simple_ms", exact_ms},
                   {"on_simple_err_away_max", base.exact_away.max},
                   {"on_simple_err_grazing_max", base.exact_grazing.max},
                   // every frame's time in run order, the tables' in theirs: the noise
                   {"baseline_ms", {{"lambert", base.lambert_ms}, {"on-simple", base.exact_ms}}},
                   {"tables", rows}};
    return {md.str(), out.dump(2) + "\n"};
}

} // namespace

std::filesystem::path lut_study_shaders(const std::string& name)
{
    return installed_or_source("lut-study/" + name,
                               std::filesystem::path(ONLAB_SOURCE_LUT_STUDY_DIR) / name);
}

std::pair<std::string, std::string> run_lut_study(const platform::HeadlessContext& context,
                                                  const ShaderLibrary& library, int frames)
{
    const Model lut_model = parse_model("on-simple+lut");
    std::vector<Variant> variants = all_variants();
    Baselines base;
    measure_errors(library, lut_model, variants, base);
    time_variants(library, lut_model, frames, variants, base);
    auto [md, out] = lut_report(context, frames, base, variants);
    // The full model's forms, measured in the same run (studies/lut_study_full.h).
    auto [full_md, full_json] = run_full_lut_study(context, library, frames);
    json report = json::parse(out);
    report["full_model"] = std::move(full_json);
    return {md + "\n" + full_md, report.dump(2) + "\n"};
}

} // namespace onlab
