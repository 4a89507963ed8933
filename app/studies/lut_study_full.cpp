// The full model's forms in the LUT study: each measured for error over the dense grid through
// the GLSL and timed in the benchmark frame, interleaved with lambert and the arithmetic on-full.
#include "studies/lut_study_full.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <vector>

#include "base/stats.h"
#include "brdf/angle_grid.h"
#include "brdf/error_units.h"
#include "brdf/models.h"
#include "lut/full_lut.h"
#include "render/eval_gl.h"
#include "render/renderer.h"
#include "scene/frame_plan.h"
#include "studies/lut_study.h"
#include "studies/sign_test_json.h"
#include "studies/timing.h"

namespace onlab {

namespace {

using json = nlohmann::ordered_json;

// One form of the full model: the arithmetic one (no table), a 2D RGBA table or a 3D one.
struct FullForm {
    enum Kind { arithmetic, table_2d, table_3d } kind;
    int size = 0;
    TexelFormat format = TexelFormat::rgba32f;
    ErrorAccumulator away, grazing;
    std::vector<double> ms;

    std::string name() const
    {
        return kind == arithmetic ? "arithmetic on-full"
               : kind == table_2d ? "2D RGBA table (on-full+lut)"
                                  : "3D table (the chapter's proposal)";
    }
    size_t bytes() const { return kind == arithmetic ? 0 : tables().back().bytes(); }
    Model model() const { return {ModelId::on_full, kind != arithmetic}; }
    // What the form's frame samples: the 3D form's shader (the study's full_lut.glsl) reads its
    // table alone, but is drawn, as before, beside the product's 2D one.
    std::vector<TableSpec> tables() const
    {
        using K = TableSpec::Kind;
        const TableSpec product{K::full,      LutMapping::sqrt_centred,
                                kFullLutSize, TexelFormat::rgba32f,
                                false,        "u_full_lut"};
        if (kind == arithmetic)
            return {};
        if (kind == table_2d)
            return {{K::full, LutMapping::sqrt_centred, size, format, false, "u_full_lut"}};
        return {product,
                {K::volume, LutMapping::sqrt_centred, size, format, false, "u_full_lut_3d"}};
    }
    ShaderLibrary library(const ShaderLibrary& product) const
    {
        return kind == table_3d ? ShaderLibrary(product.root(), lut_study_shaders("volume"))
                                : product;
    }
};

std::vector<FullForm> all_forms()
{
    std::vector<FullForm> forms;
    forms.push_back({FullForm::arithmetic});
    for (int size : {64, 128, 256, 512})
        for (TexelFormat format : {TexelFormat::rgba32f, TexelFormat::rgba16f})
            forms.push_back({FullForm::table_2d, size, format});
    for (int size : {32, 64, 128})
        for (TexelFormat format : {TexelFormat::rg32f, TexelFormat::rg16f})
            forms.push_back({FullForm::table_3d, size, format});
    return forms;
}

// Every form's error through the GLSL against the double on-full, split at near_grazing; a
// non-finite value counts as an infinite error.
void measure_errors(const ShaderLibrary& library, std::vector<FullForm>& forms)
{
    const std::vector<Angles> grid = dense_angle_grid();
    const std::vector<EvalPoint> points = eval_points(grid);
    std::vector<double> reference;
    for (const EvalPoint& p : points)
        reference.push_back(evaluate(Model{ModelId::on_full}, {0, 0, 1}, p.l, p.v, p.sigma, p.rho));
    for (FullForm& f : forms) {
        EvalOptions options;
        options.tables = f.tables();
        const auto values =
            GlEvaluator(f.library(library), {f.model()}, options).evaluate(points)[0];
        for (size_t k = 0; k < grid.size(); ++k) {
            const double e = std::isfinite(values[k])
                                 ? error_units(values[k], reference[k], grid[k].rho)
                                 : INFINITY;
            (near_grazing(grid[k]) ? f.grazing : f.away).add(e, k);
        }
    }
    std::fprintf(stderr, "bench --lut-study: error of the full model's %zu forms done\n",
                 forms.size());
}

// The benchmark frame with each form, single-sampled, interleaved with lambert; returns lambert's.
std::vector<double> time_forms(const ShaderLibrary& library, int frames,
                               std::vector<FullForm>& forms)
{
    const GridScene lambert = bench_scene(parse_model("lambert")),
                    arithmetic = bench_scene(Model{ModelId::on_full}),
                    table = bench_scene(Model{ModelId::on_full, true});
    Renderer lambert_renderer(library, 1280, 720, {Dispatch::per_model, 1, false});
    std::vector<std::unique_ptr<Renderer>> renderers;
    std::vector<TimedDraw> items = {{&lambert_renderer, &lambert}};
    for (const FullForm& f : forms) {
        renderers.push_back(std::make_unique<Renderer>(
            f.library(library), 1280, 720, RenderOptions{Dispatch::per_model, 1, false}));
        items.push_back({renderers.back().get(),
                         f.kind == FullForm::arithmetic ? &arithmetic : &table, f.tables()});
    }
    const auto progress = [&](int done) {
        std::fprintf(stderr, "bench --lut-study: full model, %d of %d repetitions done\n", done,
                     frames);
    };
    std::vector<std::vector<double>> ms = time_interleaved(items, frames, kWarmupFrames, progress);
    for (size_t i = 0; i < forms.size(); ++i)
        forms[i].ms = std::move(ms[1 + i]);
    return ms[0];
}

FullFormResult result_of(const FullForm& f, const FullForm& arithmetic)
{
    FullFormResult r;
    r.form = f.name();
    r.dimensions = f.kind == FullForm::arithmetic ? 0 : f.kind == FullForm::table_2d ? 2 : 3;
    r.size = f.size;
    r.format = f.kind == FullForm::arithmetic ? "-" : format_name(f.format);
    r.bytes = f.bytes();
    r.err_away_max = f.away.max;
    r.err_away_rms = f.away.rms();
    r.err_grazing_max = f.grazing.max;
    r.err_grazing_rms = f.grazing.rms();
    r.ms = f.ms;
    r.vs_arithmetic = sign_test(f.ms, arithmetic.ms);
    return r;
}

// Which form wins here: the fastest by the median, and each table against the arithmetic form by
// the sign test over the interleaved frames.
std::string verdict(const FullLutReport& r)
{
    int slower = 0, faster = 0, same = 0;
    const FullFormResult* fastest = &r.forms[0];
    for (const FullFormResult& f : r.forms) {
        if (median(f.ms) < median(fastest->ms))
            fastest = &f;
        if (&f == &r.forms[0])
            continue;
        if (f.vs_arithmetic.slower_beyond_noise())
            ++slower;
        else if (f.vs_arithmetic.faster_beyond_noise())
            ++faster;
        else
            ++same;
    }
    char buf[640];
    std::snprintf(buf, sizeof buf,
                  "**Which wins on this renderer (%s)?** Against the arithmetic `on-full`'s "
                  "interleaved frames, %d of %zu tables were slower, %d indistinguishable and %d "
                  "faster (sign test at the 5%% level); the fastest form by the median was the %s"
                  "%s. No GPU was lent to the session that measured this: on a GPU, where a "
                  "filtered fetch is cheap next to atan, the answer may differ, and that "
                  "difference is the finding to measure.",
                  r.renderer.c_str(), slower, r.forms.size() - 1, same, faster,
                  fastest->form.c_str(),
                  fastest->dimensions == 0
                      ? ""
                      : (", " + std::to_string(fastest->size) + " " + fastest->format).c_str());
    return buf;
}

} // namespace

FullLutReport run_full_lut_study(const platform::HeadlessContext& context,
                                 const ShaderLibrary& library, int frames)
{
    std::vector<FullForm> forms = all_forms();
    measure_errors(library, forms);
    FullLutReport report;
    report.renderer = context.description();
    report.lambert_ms = time_forms(library, frames, forms);
    for (const FullForm& f : forms)
        report.forms.push_back(result_of(f, forms[0]));
    return report;
}

std::string full_lut_markdown(const FullLutReport& r)
{
    const double lambert_ms = median(r.lambert_ms), arith_ms = median(r.forms[0].ms);
    char lambert_text[32];
    std::snprintf(lambert_text, sizeof lambert_text, "%.2f ms", lambert_ms);
    std::ostringstream md;
    md << "## The full model through a table\n\n"
       << "`on-full` three ways, in one run: arithmetic (2 atan, no table); onlab's one 2D RGBA "
          "table of its four angle factors indexed by the two cosines (`on-full+lut`, "
          "lut/full_lut.h: cos phi and the sigma factors arithmetic, no trigonometry); and the "
          "chapter's proposal, a 3D table over (cos_i, cos_r, cos phi) holding L1's and L2's "
          "angle parts (two channels; L1 alone would need one, the chapter's \"4mb\" at 128^3 "
          "half), its cosines indexed as the 2D table's and cos phi linearly, both ends on "
          "texel centres. Errors against the double `on-full` through the GLSL, as above; time: "
          "the same "
          "frame, `on-full` on every sphere, interleaved with `lambert` ("
       << lambert_text << "); \"shading\" is the median above it.\n\n"
       << verdict(r) << "\n\n"
       << "| form | size | format | bytes | max away | RMS away | max grazing | RMS grazing | ms | "
          "shading ms | x arithmetic |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    char buf[400];
    for (const FullFormResult& f : r.forms) {
        const double ms = median(f.ms);
        const std::string size =
            f.dimensions == 0 ? "-" : std::to_string(f.size) + "^" + std::to_string(f.dimensions);
        std::snprintf(buf, sizeof buf,
                      "| %s | %s | %s | %zu | %.3g | %.3g | %.3g | %.3g | %.2f | %.2f | %.2f |\n",
                      f.form.c_str(), size.c_str(), f.format.c_str(), f.bytes, f.err_away_max,
                      f.err_away_rms, f.err_grazing_max, f.err_grazing_rms, ms, ms - lambert_ms,
                      ms / arith_ms);
        md << buf;
    }
    return md.str();
}

json full_lut_json(const FullLutReport& r)
{
    const double lambert_ms = median(r.lambert_ms), arith_ms = median(r.forms[0].ms);
    json rows = json::array();
    for (const FullFormResult& f : r.forms) {
        const double ms = median(f.ms);
        rows.push_back(
            {{"form", f.form},
             {"size", f.size},
             {"format", f.format},
             {"bytes", f.bytes},
             {"err_away_max", f.err_away_max},
             {"err_away_rms", f.err_away_rms},
             {"err_grazing_max", f.err_grazing_max},
             {"err_grazing_rms", f.err_grazing_rms},
             {"ms_median", ms},
             {"shading_ms", ms - lambert_ms},
             {"ratio_to_arithmetic", ms / arith_ms},
             {"vs_arithmetic", f.dimensions == 0 ? json() : sign_test_json(f.vs_arithmetic)},
             {"ms", f.ms}});
    }
    return json{{"lambert_ms", lambert_ms}, {"forms", rows}};
}

} // namespace onlab
