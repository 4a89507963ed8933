// onlab eval and onlab compare: the models on the CPU or in the GLSL, then eval's CSV or
// compare's table on stdout.
#include "cli/eval_compare.h"

#include <cmath>
#include <iostream>

#include "base/errors.h"
#include "base/format.h"
#include "base/numbers.h"
#include "base/parse.h"
#include "cli/csv.h"
#include "cli/shared_options.h"
#include "cli/user_child.h"
#include "cli/user_options.h"
#include "platform/headless.h"
#include "render/eval_gl.h"
#include "studies/compare.h"

namespace onlab {

namespace {

// values[m][k]: models[m] at rows[k] on the chosen backend.
std::vector<std::vector<double>> eval_values(const EvalJob& job, const std::vector<EvalRow>& rows,
                                             const EvalArgs& a,
                                             platform::HeadlessPlatform platform_kind)
{
    std::vector<std::vector<double>> values(job.models.size(), std::vector<double>(rows.size()));
    if (job.backend == Backend::cpu) {
        const glm::dvec3 n(0, 0, 1);
        for (size_t m = 0; m < job.models.size(); ++m)
            for (size_t k = 0; k < rows.size(); ++k)
                values[m][k] = evaluate(job.models[m], n, light_direction(rows[k].theta_i),
                                        view_direction(rows[k].theta_r, rows[k].phi), rows[k].sigma,
                                        rows[k].rho);
        return values;
    }
    const ShaderLibrary library(glsl_dir_or_default(a.glsl_dir));
    platform::HeadlessContext context(platform_kind);
    EvalOptions options;
    options.lut_size = job.lut_size;
    options.user_params = job.params;
    options.user_limits = job.limits;
    const GlEvaluator evaluator(library, job.models, options);
    const std::vector<std::vector<float>> gl_values = evaluator.evaluate(eval_points(rows));
    for (size_t m = 0; m < job.models.size(); ++m)
        for (size_t k = 0; k < rows.size(); ++k)
            values[m][k] = gl_values[m][k];
    return values;
}

std::string compare_report_text(const CompareReport& report, const std::string& backend)
{
    std::string out;
    out += format_text(
        "Error against `%s` (C++ double) of each model (%s backend), in pi Lr/(rho E0), "
        "over %zu points: theta_i, theta_r in [0, 90] deg, phi in [0, 360] deg, "
        "sigma in [0, pi/2], rho 1 and 0.5. \"Away\" is both theta <= %.0f deg.\n\n",
        report.reference.name().c_str(), backend.c_str(), report.points, kGrazingDeg);
    out += "| model | max | at (theta_i, theta_r, phi deg; sigma) | RMS | max away | RMS away "
           "| non-finite |\n|---|---|---|---|---|---|---|\n";
    for (const ModelComparison& c : report.models) {
        const std::string at =
            c.all.count == 0
                ? "-"
                : format_text("%.2f, %.2f, %.0f; %.3g", c.worst.theta_i * 180 / kPi,
                              c.worst.theta_r * 180 / kPi, c.worst.phi * 180 / kPi, c.worst.sigma);
        out += format_text("| %s | %.3g | %s | %.3g | %.3g | %.3g | %zu |\n",
                           c.model.name().c_str(), c.all.max, at.c_str(), c.all.rms(), c.away.max,
                           c.away.rms(), c.all.non_finite);
    }
    return out;
}

// eval's output: the rows as given, each model's value after them.
std::string eval_output(const EvalJob& job, const std::vector<EvalRow>& rows,
                        const std::vector<std::vector<double>>& values)
{
    std::string out = kEvalHeader;
    for (const Model& m : job.models)
        out += "," + m.name();
    out += '\n';
    for (size_t k = 0; k < rows.size(); ++k) {
        out += rows[k].text;
        for (size_t m = 0; m < job.models.size(); ++m)
            out += "," + csv_number(values[m][k]);
        out += '\n';
    }
    return out;
}

std::string same(std::string bytes) { return bytes; }

} // namespace

Backend parse_backend(const std::string& name)
{
    if (name == "cpu")
        return Backend::cpu;
    if (name == "gl")
        return Backend::gl;
    throw UsageError("--backend '" + name + "': expected cpu or gl");
}

EvalJob eval_job(const EvalArgs& a)
{
    const Backend backend = parse_backend(a.backend);
    std::vector<Model> models = models_or_all(a.models);
    if (backend == Backend::cpu)
        for_option("--models", [&] { require_builtin(models); });
    const int lut_size = parse_whole("--lut-size", a.lut_size, kMinLutSize, kMaxLutSize);
    UserParams params = user_params(a.params);
    load_user_models(models, params, a.limits); // a bad file or --param: before stdin is read
    return {backend, std::move(models), lut_size, std::move(params), a.limits};
}

CompareJob compare_job(const CompareArgs& a)
{
    const Backend backend = parse_backend(a.backend);
    std::vector<Model> models = models_or_all(a.models);
    if (backend == Backend::cpu)
        for_option("--models", [&] { require_builtin(models); });
    const Model reference = parse_model(a.reference);
    for_option("--reference", [&] { require_builtin({reference}); }); // it is the C++ double
    UserParams params = user_params(a.params);
    std::vector<UserShader> users = load_user_models(models, params, a.limits);
    return {backend, std::move(models), reference, std::move(params), a.limits, std::move(users)};
}

int run_eval(const EvalArgs& a, const std::string& platform_name)
{
    const platform::HeadlessPlatform platform_kind = headless_platform(platform_name);
    const EvalJob job = eval_job(a);
    // Read here, before any fork: a user model's child inherits stdin but never reads it.
    const std::vector<EvalRow> rows = read_eval_csv(std::cin, "stdin");
    // Everything is formatted before anything is written: no partial output on error.
    const std::string out = run_user_work(
        user_child(job.models, job.limits, a.timeout, "evaluating"),
        [&] { return eval_output(job, rows, eval_values(job, rows, a, platform_kind)); }, same,
        same);
    return write_stdout(out);
}

int run_compare(const CompareArgs& a, const std::string& platform_name)
{
    const platform::HeadlessPlatform platform_kind = headless_platform(platform_name);
    const CompareJob job = compare_job(a);
    if (job.backend == Backend::cpu) {
        const std::string text =
            compare_report_text(compare_cpu(job.models, job.reference), a.backend);
        return write_stdout(text);
    }
    const std::string text = run_user_work(
        user_child(job.models, job.limits, a.timeout, "comparing"),
        [&] {
            const ShaderLibrary library(glsl_dir_or_default(a.glsl_dir));
            const platform::HeadlessContext context(platform_kind);
            EvalOptions options;
            options.user_params = job.params;
            options.user_limits = job.limits;
            std::string out = compare_report_text(
                compare_gl(context, library, job.models, job.reference, options), a.backend);
            // What a user model's figures were measured on: its files and its parameters' values.
            for (const std::string& line : user_report_lines(job.users, job.params))
                out += "\n" + line + "\n";
            return out;
        },
        same, same);
    return write_stdout(text);
}

} // namespace onlab
