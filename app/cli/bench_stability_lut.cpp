// onlab bench, onlab stability and onlab lut: options checked, the study run in a context made
// here, its figures written where asked and its table printed.
#include "cli/bench_stability_lut.h"

#include <cstdio>
#include <filesystem>
#include <tuple>

#include "base/errors.h"
#include "base/files.h"
#include "base/parse.h"
#include "cli/shared_options.h"
#include "cli/user_child.h"
#include "cli/user_options.h"
#include "lut/sin_tan_lut.h"
#include "platform/headless.h"
#include "render/image_output.h"
#include "render/lut_preview.h"
#include "studies/error_budget.h"
#include "studies/lut_study.h"
#include "studies/scaling.h"
#include "studies/stability.h"

namespace fs = std::filesystem;

namespace onlab {

namespace {

// --error-table, --scaling or --lut-study: one study instead of the bench itself.
int run_bench_study(const BenchArgs& a, const BenchOptions& o, const ShaderLibrary& library,
                    platform::HeadlessPlatform platform_kind)
{
    const platform::HeadlessContext context(platform_kind);
    if (!a.error_table.empty()) {
        write_text_file(a.error_table,
                        error_table_json(measure_error_table(context, library, o.frames)));
        if (!is_standard_output(a.error_table))
            std::fprintf(stderr, "onlab: wrote %s\n", a.error_table.c_str());
        return 0;
    }
    std::string markdown, json;
    if (a.scaling) {
        const ScalingReport report = run_scaling(context, library, o.frames, o.samples,
                                                 o.also_mesh ? Geometry::impostor : o.geometry);
        markdown = scaling_markdown(report);
        json = scaling_json(report);
    } else {
        const LutStudyReport report = run_lut_study(context, library, o.frames);
        markdown = lut_study_markdown(report);
        json = lut_study_json(report);
    }
    Outputs outputs;
    stage_if_given(outputs, a.json, json);
    stage_if_given(outputs, a.markdown, markdown);
    stage_report(outputs, markdown);
    outputs.commit();
    return 0;
}

} // namespace

const char* geometry_word(Geometry geometry)
{
    return geometry == Geometry::mesh ? "mesh" : "impostor";
}

const char* format_word(GLenum color_format)
{
    return color_format == GL_RGBA32F ? "rgba32f" : "rgba16f";
}

BenchOptions bench_options(const BenchArgs& a)
{
    BenchOptions o;
    const Size size = parse_size("--size", a.size);
    o.width = size.width;
    o.height = size.height;
    o.frames = parse_positive_int("--frames", a.frames, 100000);
    std::tie(o.rows, o.columns) = parse_whole_pair("--grid", a.grid, 1, 128, "ROWSxCOLUMNS");
    o.samples = parse_positive_int("--samples", a.samples, 16);
    o.models = models_or_all(a.models);
    o.timing_only = a.timing_only;
    o.user_params = user_params(a.params);
    o.user_limits = a.limits;
    load_user_models(o.models, o.user_params, a.limits); // refused before any work
    if (a.dispatch == "uniform")
        o.dispatch = Dispatch::uniform_switch;
    else if (a.dispatch == "both")
        o.also_uniform_switch = true;
    else if (a.dispatch != "per-model")
        throw UsageError("--dispatch '" + a.dispatch + "': expected per-model, uniform or both");
    o.also_mesh = a.geometry == "both"; // the impostors, and the mesh beside them
    if (a.geometry == geometry_word(Geometry::mesh))
        o.geometry = Geometry::mesh;
    else if (o.also_mesh || a.geometry == geometry_word(Geometry::impostor))
        o.geometry = Geometry::impostor;
    else
        throw UsageError("--geometry '" + a.geometry + "': expected impostor, mesh or both");
    if (a.format == format_word(GL_RGBA32F))
        o.color_format = GL_RGBA32F;
    else if (a.format == format_word(GL_RGBA16F))
        o.color_format = GL_RGBA16F;
    else
        throw UsageError("--format '" + a.format + "': expected rgba16f or rgba32f");
    return o;
}

int run_bench_command(const BenchArgs& a, const std::string& platform_name)
{
    const platform::HeadlessPlatform platform_kind = headless_platform(platform_name);
    const BenchOptions o = bench_options(a);
    check_output_paths({{"--json", a.json}, {"--markdown", a.markdown}});
    const ShaderLibrary library(glsl_dir_or_default(a.glsl_dir));
    if (a.scaling && a.lut_study)
        throw UsageError("--scaling and --lut-study: one study a run");
    if (!a.error_table.empty())
        check_output_path(a.error_table); // the study alone runs: --json and --markdown unused
    if (!a.error_table.empty() || a.scaling || a.lut_study)
        return run_bench_study(a, o, library, platform_kind);
    // The markdown and the JSON, made where the models run: in a child for a user model.
    const std::vector<std::string> texts =
        run_user_texts(user_child(o.models, o.user_limits, a.timeout, "benchmarking"), 2, [&] {
            const platform::HeadlessContext context(platform_kind);
            const BenchReport report = run_bench(context, library, o);
            return std::vector<std::string>{bench_markdown(report), bench_json(report)};
        });
    const std::string& markdown = texts[0];
    Outputs outputs;
    stage_if_given(outputs, a.json, texts[1]);
    stage_if_given(outputs, a.markdown, markdown);
    stage_report(outputs, markdown);
    outputs.commit();
    return 0;
}

int run_stability(const StabilityArgs& a, const std::string& platform_name)
{
    const platform::HeadlessPlatform platform_kind = headless_platform(platform_name);
    const std::vector<Model> models = models_or_all(a.models);
    StabilityOptions options;
    options.eval.user_params = user_params(a.params);
    options.eval.user_limits = a.limits;
    load_user_models(models, options.eval.user_params, a.limits);
    check_output_paths({{"--json", a.json}, {"--markdown", a.markdown}});
    const ShaderLibrary library(glsl_dir_or_default(a.glsl_dir));
    const std::vector<std::string> texts =
        run_user_texts(user_child(models, a.limits, a.timeout, "probing"), 2, [&] {
            const platform::HeadlessContext context(platform_kind);
            const StabilityReport report = measure_stability(context, library, models, options);
            return std::vector<std::string>{stability_markdown(report), stability_json(report)};
        });
    const std::string& markdown = texts[0];
    Outputs outputs;
    stage_if_given(outputs, a.json, texts[1]);
    stage_if_given(outputs, a.markdown,
                   "# Numerical stability at the extremes\n\nGenerated by "
                   "`build/onlab stability --markdown docs/stability.md`.\n\n" +
                       markdown);
    if (a.json.empty() && a.markdown.empty())
        outputs.stage("-", markdown);
    outputs.commit();
    return 0;
}

LutJob lut_job(const LutArgs& a)
{
    const int size = parse_whole("--size", a.size, kMinLutSize, kMaxLutSize);
    for_option("--out", [&] { check_not_standard_output(a.out); });
    if (lower_extension(a.out) != ".exr")
        throw UsageError("--out '" + a.out + "': a lookup table is written as .exr");
    check_output_path(a.out);
    if (!a.preview.empty()) {
        for_option("--preview", [&] { check_not_standard_output(a.preview); });
        if (lower_extension(a.preview) != ".png")
            throw UsageError("--preview '" + a.preview + "': the preview is written as .png");
        for_option("--preview", [&] { check_writable(a.preview); });
        check_output_paths({{"--out", a.out}, {"--preview", a.preview}});
    }
    return {size, a.out, a.chapter, a.preview};
}

int run_lut(const LutArgs& a)
{
    const LutJob job = lut_job(a);
    if (job.chapter && job.size != 512)
        std::fprintf(stderr, "onlab: note: the chapter's table is 512^2; writing %d^2 as asked\n",
                     job.size);
    const SinTanLut lut = job.chapter ? make_chapter_lut(job.size) : make_onlab_lut(job.size);
    const Metadata metadata{{"lut", lut.description},
                            {"axes", "x = N.V, y = N.L (row 0 = first texel row)"}};
    // The table and its preview renamed together: a preview that fails leaves no table behind.
    Outputs outputs;
    write_float_exr(outputs, lut.size, lut.size, lut.texels, job.out, metadata);
    if (!job.preview.empty()) {
        const std::string title = std::string(job.chapter ? "the chapter's" : "onlab's") +
                                  " sin(alpha) tan(beta) table, " + std::to_string(job.size) +
                                  "^2, row 0 at the top";
        write_lut_preview(outputs, lut,
                          job.chapter ? LutMapping::chapter_offset : LutMapping::sqrt_centred,
                          title, job.preview, metadata);
    }
    outputs.commit();
    std::fprintf(stderr, "onlab: wrote %s (%s)\n", job.out.c_str(), lut.description.c_str());
    if (!job.preview.empty())
        std::fprintf(stderr, "onlab: wrote %s (%dx%d preview)\n", job.preview.c_str(),
                     LutPreviewLayout::width, LutPreviewLayout::height);
    return 0;
}

} // namespace onlab
