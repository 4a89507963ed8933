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
#include "studies/sign_test_json.h"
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

LutStudyReport report_of(const platform::HeadlessContext& context, int frames, Baselines& base,
                         const std::vector<Variant>& variants)
{
    LutStudyReport r;
    r.renderer = context.description();
    r.frames = frames;
    r.lambert_ms = std::move(base.lambert_ms);
    r.exact_ms = std::move(base.exact_ms);
    r.exact_away_max = base.exact_away.max;
    r.exact_grazing_max = base.exact_grazing.max;
    for (const Variant& v : variants)
        r.tables.push_back({mapping_name(v.mapping()), format_name(v.table.format), v.filter_name(),
                            v.table.size, v.table.bytes(), v.away.max, v.away.rms(), v.grazing.max, v.ms,
                            sign_test(v.ms, r.exact_ms), std::nullopt});
    for (LutTableResult& t : r.tables)
        for (const LutTableResult& linear : r.tables)
            if (t.filter == "nearest" && linear.filter == "linear" && t.mapping == linear.mapping &&
                t.size == linear.size && t.format == linear.format)
                t.vs_linear = sign_test(t.ms, linear.ms);
    return r;
}

} // namespace

std::filesystem::path lut_study_shaders(const std::string& name)
{
    return installed_or_source("lut-study/" + name,
                               std::filesystem::path(ONLAB_SOURCE_LUT_STUDY_DIR) / name);
}

LutStudyReport run_lut_study(const platform::HeadlessContext& context, const ShaderLibrary& library,
                             int frames)
{
    const Model lut_model = parse_model("on-simple+lut");
    std::vector<Variant> variants = all_variants();
    Baselines base;
    measure_errors(library, lut_model, variants, base);
    time_variants(library, lut_model, frames, variants, base);
    LutStudyReport report = report_of(context, frames, base, variants);
    // The full model's forms, measured in the same run (studies/lut_study_full.h).
    report.full = run_full_lut_study(context, library, frames);
    return report;
}

std::string lut_study_markdown(const LutStudyReport& r)
{
    const double lambert_ms = median(r.lambert_ms), exact_ms = median(r.exact_ms);
    std::ostringstream md;
    char buf[320];
    std::snprintf(buf, sizeof buf, "%.3g away, %.3g at grazing", r.exact_away_max,
                  r.exact_grazing_max);
    md << "`on-simple+lut` with each table against the double `on-simple`, in pi Lr/(rho E0), over "
          "the dense angle grid (away: both theta <= 80 deg). Time: the benchmark frame, 1280x720, "
          "single-sampled RGBA32F, 24 spheres, median of "
       << r.frames << " interleaved frames; " << r.renderer << ".\n\n"
       << "Baselines in the same run: `lambert` " << lambert_ms
       << " ms; the exact trig-free `on-simple` " << exact_ms
       << " ms (its error, float rounding only: " << buf << ").\n\n"
       << "| mapping | size | format | filter | bytes | max away | RMS away | max grazing | ms | "
          "x on-simple |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const LutTableResult& t : r.tables) {
        const double ms = median(t.ms);
        std::snprintf(buf, sizeof buf,
                      "| %s | %d | %s | %s | %zu | %.3g | %.3g | %.3g | %.2f | %.2f |\n",
                      t.mapping.c_str(), t.size, t.format.c_str(), t.filter.c_str(), t.bytes,
                      t.err_away_max, t.err_away_rms, t.err_grazing_max, ms, ms / exact_ms);
        md << buf;
    }
    return md.str() + "\n" + full_lut_markdown(r.full);
}

std::string lut_study_json(const LutStudyReport& r)
{
    const double lambert_ms = median(r.lambert_ms), exact_ms = median(r.exact_ms);
    json rows = json::array();
    for (const LutTableResult& t : r.tables) {
        const double ms = median(t.ms);
        rows.push_back({{"mapping", t.mapping},
                        {"size", t.size},
                        {"format", t.format},
                        {"filter", t.filter},
                        {"bytes", t.bytes},
                        {"err_away_max", t.err_away_max},
                        {"err_away_rms", t.err_away_rms},
                        {"err_grazing_max", t.err_grazing_max},
                        {"ms_median", ms},
                        {"ratio_to_on_simple", ms / exact_ms},
                        {"vs_on_simple", sign_test_json(t.vs_exact)},
                        {"vs_linear", t.vs_linear ? sign_test_json(*t.vs_linear) : json()},
                        {"ms", t.ms}});
    }
    return json{{"renderer", r.renderer},
                {"frames", r.frames},
                {"sign_test_level", SignTest::kLevel},
                {"lambert_ms", lambert_ms},
                {"on_simple_ms", exact_ms},
                {"on_simple_err_away_max", r.exact_away_max},
                {"on_simple_err_grazing_max", r.exact_grazing_max},
                // every frame's time in run order, the tables' in theirs: the noise
                {"baseline_ms", {{"lambert", r.lambert_ms}, {"on-simple", r.exact_ms}}},
                {"tables", rows},
                {"full_model", full_lut_json(r.full)}}
               .dump(2) +
           "\n";
}

} // namespace onlab
