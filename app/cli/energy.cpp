// onlab albedo and onlab truth.
#include "cli/energy.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>

#include "base/errors.h"
#include "base/files.h"
#include "base/format.h"
#include "base/numbers.h"
#include "base/parse.h"
#include "brdf/albedo.h"
#include "brdf/models.h"
#include "cli/csv.h"
#include "cli/eval_compare.h"
#include "cli/shared_options.h"
#include "cli/user_child.h"
#include "cli/user_options.h"
#include "platform/headless.h"
#include "render/eval_gl.h"
#include "truth/vcavity.h"

namespace onlab {

std::string default_albedo_models()
{
    std::vector<Model> models;
    for (const Model& m : all_models())
        if (!m.lut)
            models.push_back(m);
    return join_names(models);
}

namespace {

// 0, 5, ..., 85 and 89 degrees: grazing light without the limit itself.
std::vector<double> default_angles()
{
    std::vector<double> a;
    for (int d = 0; d <= 85; d += 5)
        a.push_back(d * kPi / 180);
    a.push_back(89 * kPi / 180);
    return a;
}

struct Furnace {
    double min = INFINITY, max = -INFINITY;
};

// E(theta_i) of one model, on the CPU (the double reference) or through its GLSL.
class AlbedoIntegrator {
  public:
    explicit AlbedoIntegrator(const AlbedoJob& job, const std::string& glsl_dir,
                              const std::string& platform)
    {
        if (!job.gl)
            return;
        library_ = std::make_unique<ShaderLibrary>(glsl_dir_or_default(glsl_dir));
        context_ = std::make_unique<platform::HeadlessContext>(headless_platform(platform));
        EvalOptions options;
        options.user_params = job.params;
        options.user_limits = job.limits;
        for (const Model& m : job.models) // one each: only its own program compiled
            evaluators_.push_back(
                std::make_unique<GlEvaluator>(*library_, std::vector<Model>{m}, options));
    }

    Albedo operator()(size_t m, const Model& model, double theta, double sigma, double rho) const
    {
        if (evaluators_.empty())
            return directional_albedo(model, theta, sigma, rho);
        return directional_albedo_batched(
            [&](const std::vector<std::pair<glm::dvec3, glm::dvec3>>& light_view) {
                std::vector<EvalPoint> points;
                points.reserve(light_view.size());
                for (const auto& [l, v] : light_view)
                    points.push_back({l, v, sigma, rho});
                const std::vector<float> f = evaluators_[m]->evaluate(points)[0];
                return std::vector<double>(f.begin(), f.end());
            },
            theta);
    }

  private:
    std::unique_ptr<ShaderLibrary> library_;
    std::unique_ptr<platform::HeadlessContext> context_;
    std::vector<std::unique_ptr<GlEvaluator>> evaluators_;
};

} // namespace

AlbedoJob albedo_job(const AlbedoArgs& a)
{
    AlbedoJob job;
    job.models = a.models.empty()
                     ? parse_model_list(default_albedo_models())
                     : for_option("--models", [&] { return parse_model_list(a.models); });
    const auto given = sigmas_or_roughness(a.sigmas, a.roughness, "the sigmas");
    job.in_r = given && given->unit == RoughnessUnit::r;
    job.sigmas = given ? given->sigmas : parse_sigmas("--sigmas", kDefaultAlbedoSigmas);
    job.rho = parse_rho("--rho", a.rho);
    job.angles = a.angles.empty() ? default_angles() : parse_incidence_angles("--angles", a.angles);
    job.gl = parse_backend(a.backend) == Backend::gl;
    if (!job.gl)
        for_option("--models", [&] { require_builtin(job.models); });
    job.params = user_params(a.params);
    job.limits = a.limits;
    job.users = load_user_models(job.models, job.params, job.limits);
    check_output_paths({{"--markdown", a.markdown}});
    return job;
}

namespace {

// Albedo's CSV, its white-furnace table and the line on its quadrature, from the integrator made
// here: in a user model's child, its context and programs too.
std::vector<std::string> albedo_texts(const AlbedoJob& job, const AlbedoArgs& a)
{
    const AlbedoIntegrator integrate(job, a.glsl_dir, a.platform);
    const std::vector<Model>& models = job.models;
    const std::vector<double>& sigmas = job.sigmas;
    const double rho = job.rho;
    const std::vector<double>& angles = job.angles;

    // The unit in the header: sigma in radians; r, where given, dimensionless (docs/roughness.md).
    std::string csv =
        job.in_r ? "model,r,sigma,rho,theta_i,albedo\n" : "model,sigma,rho,theta_i,albedo\n";
    double worst_error = 0;
    std::string worst_at = "-";
    std::vector<std::vector<Furnace>> furnace(models.size(), std::vector<Furnace>(sigmas.size()));
    for (size_t m = 0; m < models.size(); ++m)
        for (size_t s = 0; s < sigmas.size(); ++s)
            for (double theta : angles) {
                const Albedo e = integrate(m, models[m], theta, sigmas[s], rho);
                csv += models[m].name() + "," +
                       (job.in_r ? csv_number(fon_r_of_sigma(sigmas[s])) + "," : "") +
                       csv_number(sigmas[s]) + "," + csv_number(rho) + "," + csv_number(theta) +
                       "," + csv_number(e.value) + "\n";
                if (!(e.error <= worst_error)) { // a NaN error is the worst
                    worst_error = e.error;
                    worst_at = models[m].name() + " at sigma " + csv_number(sigmas[s]) +
                               ", theta_i " + csv_number(theta);
                }
                const double white =
                    rho == 1 ? e.value : integrate(m, models[m], theta, sigmas[s], 1.0).value;
                Furnace& f = furnace[m][s];
                f.min = std::isnan(white) ? NAN : std::min(f.min, white);
                f.max = std::isnan(white) ? NAN : std::max(f.max, white);
            }

    // The white furnace: rho = 1, E(theta_i) over the angles; a model that loses no energy
    // gives 1 at every angle, and none may give more.
    std::string md = "White furnace (rho = 1): the directional albedo E(theta_i) over theta_i = " +
                     std::to_string(angles.size()) +
                     " angles; 1 is a surface that loses nothing. Quadrature error at most " +
                     csv_number(worst_error) + ".\n\n| model | " + (job.in_r ? "r | " : "") +
                     "sigma (rad) | min E | max E | max abs(1 - E) |\n|---|---|---|---|---|" +
                     (job.in_r ? "---|" : "") + "\n";
    for (size_t m = 0; m < models.size(); ++m)
        for (size_t s = 0; s < sigmas.size(); ++s) {
            const Furnace& f = furnace[m][s];
            const std::string r = job.in_r ? format_text("%.4g | ", fon_r_of_sigma(sigmas[s])) : "";
            md += format_text("| %s | %s%.6g | %.6f | %.6f | %.2e |\n", models[m].name().c_str(),
                              r.c_str(), sigmas[s], f.min, f.max,
                              std::max(std::abs(1 - f.min), std::abs(1 - f.max)));
        }
    const std::string worst = format_text("%.2g", worst_error);
    return {csv, md,
            std::string("albedo: product Gauss-Legendre, 48^2 points on each of 4 smooth pieces; "
                        "the largest difference from 24^2 points is ") +
                worst + " (" + worst_at + ")\n"};
}

} // namespace

int run_albedo(const AlbedoArgs& a)
{
    const AlbedoJob job = albedo_job(a);
    const std::vector<std::string> texts =
        run_user_texts(user_child(job.models, job.limits, a.timeout, "integrating"), 3,
                       [&] { return albedo_texts(job, a); });
    const std::string &csv = texts[0], &md = texts[1];
    Outputs outputs;
    stage_if_given(outputs, a.markdown, md);
    stage_report(outputs, csv); // unless --markdown - took standard output
    outputs.commit();
    for (const std::string& line : user_report_lines(job.users, job.params))
        std::fprintf(stderr, "%s\n", line.c_str());
    std::fprintf(stderr, "%s%s", texts[2].c_str(), md.c_str());
    return 0;
}

truth::Options truth_options(const TruthArgs& a)
{
    truth::Options options;
    // At least 2: a standard error needs two.
    options.samples = std::uint64_t(parse_whole("--samples", a.samples, 2, 1'000'000'000));
    const std::optional<double> seed = parse_finite(a.seed);
    if (!seed || *seed != std::floor(*seed) || *seed < 0 || *seed > 0x1p53)
        throw UsageError("--seed '" + a.seed + "': expected a whole number from 0 to 2^53");
    options.seed = std::uint64_t(*seed);
    if (!a.threads.empty())
        options.threads = unsigned(parse_positive_int("--threads", a.threads, 1024));
    if (a.density == "angle")
        options.density = truth::SlopeDensity::angle;
    else if (a.density != "solid-angle")
        throw UsageError("--slope-density '" + a.density + "': expected solid-angle or angle");
    return options;
}

int run_truth(const TruthArgs& a)
{
    truth::Options options = truth_options(a);
    const std::vector<EvalRow> rows = read_eval_csv(std::cin, "stdin", kTruthTheta);
    std::vector<truth::Query> queries;
    for (const EvalRow& r : rows)
        queries.push_back({r.theta_i, r.theta_r, r.phi, r.sigma, r.rho});
    std::mutex progress_lock;
    int last_percent = -1;
    options.progress = [&](std::size_t done, std::size_t all) {
        const std::lock_guard<std::mutex> lock(progress_lock);
        const int percent = int(100 * done / std::max<std::size_t>(all, 1));
        if (percent / 10 != last_percent / 10) {
            std::fprintf(stderr, "truth: %d%% of %zu rows x %llu samples\n", percent, rows.size(),
                         static_cast<unsigned long long>(options.samples));
            last_percent = percent;
        }
    };
    const std::vector<truth::Result> results = truth::simulate(queries, options);

    // Formatted in full before anything is written: no partial output on error.
    std::string out = std::string(kEvalHeader) +
                      ",truth_1bounce,stderr_1bounce,truth_all,stderr_all" +
                      (a.two_bounce ? ",truth_2bounce,stderr_2bounce" : "") + "\n";
    for (size_t k = 0; k < rows.size(); ++k) {
        const truth::Result& t = results[k];
        out += rows[k].text + "," + csv_number(t.truth_1bounce) + "," +
               csv_number(t.stderr_1bounce) + "," + csv_number(t.truth_all) + "," +
               csv_number(t.stderr_all);
        if (a.two_bounce)
            out += "," + csv_number(t.truth_2bounce) + "," + csv_number(t.stderr_2bounce);
        out += "\n";
    }
    const int written = write_stdout(out);
    // A path stopped by the bounce cap leaves its remaining energy out: only at rho = 1, in
    // nearly closed slots, and most with light and view both near the normal (docs/truth.md).
    for (size_t k = 0; k < rows.size(); ++k)
        if (results[k].capped > 0)
            std::fprintf(stderr,
                         "truth: stdin line %zu: %llu of %llu paths reached the bounce cap (%u): "
                         "truth_all may be low by more than its standard error\n",
                         rows[k].line, static_cast<unsigned long long>(results[k].capped),
                         static_cast<unsigned long long>(results[k].samples), options.max_bounces);
    return written;
}

} // namespace onlab
