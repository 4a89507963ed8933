// onlab check: options checked here, the GL work in check_work run in a child by run_isolated
// (base/isolate.h), the files written by this process, the verdict as the exit code.
#include "cli/check.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "base/errors.h"
#include "base/files.h"
#include "base/isolate.h"
#include "base/parse.h"
#include "cli/command_line_parts.h"
#include "cli/limit_options.h"
#include "cli/shared_options.h"
#include "cli/user_options.h"
#include "platform/headless.h"
#include "render/image_output.h"
#include "studies/check.h"
#include "studies/check_image.h"
#include "user/user_shader.h"

namespace onlab {

namespace {

// The shader checked: file:PATH or PATH, or a built-in model's name (onlab's own GLSL, the
// report's own check). A file is read and checked in the child (check_work), within --timeout and
// --memory-limit, as everything done with a stranger's text is.
Model checked_model(const std::string& path, const UserParams& params)
{
    if (path.empty())
        throw UsageError("check: a shader PATH is required");
    Model m{ModelId::user, false, path};
    if (path.rfind("file:", 0) == 0)
        m = parse_model(path);
    else
        for (const Model& b : all_models())
            if (b.name() == path)
                m = b;
    if (!m.is_user() && !params.empty())
        throw UsageError("--param '" + printable(params.begin()->first) + "': " + m.name() +
                         " has no parameters");
    return m;
}

std::optional<Model> against_model(const std::string& name)
{
    if (name.empty())
        return std::nullopt;
    const Model m = for_option("--against", [&] { return parse_model(name); });
    for (const Model& c : check_candidates())
        if (c == m)
            return m;
    throw UsageError("--against '" + printable(name) + "': check compares with " +
                     join_names(check_candidates()));
}

void put(std::string& out, const void* data, uint64_t bytes)
{
    out.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    out.append(static_cast<const char*>(data), bytes);
}

std::string take(const std::string& in, size_t& at)
{
    uint64_t bytes = 0;
    if (in.size() < at + sizeof bytes)
        throw EnvironmentError("check: the measurement's results came back cut short");
    std::memcpy(&bytes, in.data() + at, sizeof bytes);
    at += sizeof bytes;
    if (in.size() - at < bytes)
        throw EnvironmentError("check: the measurement's results came back cut short");
    at += bytes;
    return in.substr(at - bytes, bytes);
}

} // namespace

CheckJob check_job(const CheckArgs& a)
{
    const UserParams params = user_params(a.params);
    CheckJob job{checked_model(a.path, params),
                 against_model(a.against),
                 std::nullopt,
                 params,
                 a.markdown,
                 a.json,
                 a.image,
                 a.glsl_dir,
                 a.platform,
                 !a.no_cost};
    if (!a.tolerance.empty() && a.against.empty())
        throw UsageError("--tolerance '" + printable(a.tolerance) +
                         "': given without --against MODEL, it bounds nothing");
    double tolerance = 0;
    const std::string given = a.tolerance.empty() ? std::string(kDefaultTolerance) : a.tolerance;
    if (!parse_finite(given, tolerance) || tolerance < 0)
        throw UsageError("--tolerance '" + printable(given) +
                         "': a number at least 0 expected (pi Lr/(rho E0))");
    if (job.against)
        job.tolerance = tolerance;
    if (a.beyond_domain && a.against.empty())
        throw UsageError("--beyond-domain: given without --against MODEL, it counts in no verdict");
    job.beyond_domain = a.beyond_domain;
    job.limits = a.limits;
    job.timeout_seconds = a.timeout;
    headless_platform(a.platform); // refused here, before any work
    if (!a.image.empty())
        for_option("--image", [&] { check_writable(a.image); });
    check_output_paths({{"--markdown", a.markdown}, {"--json", a.json}, {"--image", a.image}});
    return job;
}

std::string serialize(const CheckResult& r)
{
    std::string out;
    put(out, r.markdown.data(), r.markdown.size());
    put(out, r.json.data(), r.json.size());
    const int32_t head[3] = {r.verdict, r.image_width, r.image_height};
    put(out, head, sizeof head);
    put(out, r.image_rgb.data(), r.image_rgb.size() * sizeof(float));
    put(out, r.reason.data(), r.reason.size());
    return out;
}

CheckResult deserialize_check(const std::string& bytes)
{
    CheckResult r;
    size_t at = 0;
    r.markdown = take(bytes, at);
    r.json = take(bytes, at);
    const std::string head = take(bytes, at), rgb = take(bytes, at);
    r.reason = take(bytes, at);
    int32_t h[3] = {-1, 0, 0};
    if (head.size() != sizeof h || rgb.size() % sizeof(float) != 0)
        throw EnvironmentError("check: the measurement's results came back malformed");
    std::memcpy(h, head.data(), sizeof h);
    r.verdict = h[0], r.image_width = h[1], r.image_height = h[2];
    r.image_rgb.resize(rgb.size() / sizeof(float));
    if (!rgb.empty()) // no --image: memcpy's pointers must not be null, even for 0 bytes
        std::memcpy(r.image_rgb.data(), rgb.data(), rgb.size());
    if (r.image_rgb.size() != size_t(r.image_width) * size_t(r.image_height) * 3)
        throw EnvironmentError("check: the measurement's image came back malformed");
    return r;
}

std::string check_work(const CheckJob& job)
{
    // A missing file, a bad include, a clash with onlab's names or a bad --param: refused before
    // any GL work, in one line.
    if (job.model.is_user())
        load_user_models({job.model}, job.params, job.limits);
    const ShaderLibrary library(glsl_dir_or_default(job.glsl_dir));
    const platform::HeadlessContext context(headless_platform(job.platform));
    std::optional<CheckCostOptions> cost;
    if (job.cost)
        cost = CheckCostOptions{};
    EvalOptions options;
    options.user_params = job.params;
    options.user_limits = job.limits;
    const CheckReport report = check_gl(context, library, job.model, options, cost);
    std::optional<CheckVerdict> verdict;
    if (job.against)
        verdict = check_verdict(report, *job.against, *job.tolerance, job.beyond_domain);
    CheckResult r;
    r.markdown = check_markdown(report, job.against, verdict);
    r.json = check_json(report, job.against, verdict);
    r.verdict = verdict ? int(verdict->pass) : -1;
    r.reason = verdict ? verdict->reason : "";
    if (!job.image.empty()) {
        const Image image = check_image(library, job.model, report.closest_model().model, options);
        r.image_width = image.width, r.image_height = image.height, r.image_rgb = image.rgb;
    }
    return serialize(r);
}

int run_check(const CheckArgs& a)
{
    const CheckJob job = check_job(a);
    // Every GL step in a child (the driver may crash, hang or blow up on a stranger's shader);
    // this process made no GL context and writes the files.
    IsolateLimits limits;
    limits.memory_bytes = job.limits.memory_bytes;
    limits.seconds = job.timeout_seconds;
    limits.what = "checking " + printable(job.model.name());
    const CheckResult r = deserialize_check(run_isolated([&] { return check_work(job); }, limits));
    // Every file staged before any is renamed: one that fails leaves none of the others.
    Outputs outputs;
    stage_if_given(outputs, job.json, r.json);
    stage_if_given(outputs, job.markdown, r.markdown);
    if (!job.image.empty())
        write_image(outputs, {r.image_width, r.image_height, r.image_rgb}, job.image,
                    {{"check", job.model.name()}});
    stage_report(outputs, r.markdown); // unless --json - or --markdown - took standard output
    outputs.commit();
    if (r.verdict == 0) // why, in one line: the reason has no line end (studies/check.h)
        std::fprintf(stderr, "onlab: check: %s fails against %s within %s: %s\n",
                     printable(job.model.name()).c_str(), job.against->name().c_str(),
                     exact_number(*job.tolerance).c_str(), r.reason.c_str());
    return r.verdict == 0 ? 1 : 0;
}

CLI::App* add_check(CLI::App& app, CheckArgs& a)
{
    using namespace detail;
    CLI::App* check = app.add_subcommand(
        "check", "measure a shader against the paper's models: error, scale, roughness mapping, "
                 "reciprocity, breakdowns, energy, cost (docs/check.md)");
    // An empty type name: CLI11 prints a positional's name before it, so kPath would say PATH
    // twice (and the default, TEXT, says nothing).
    check->add_option("PATH", a.path, "the shader: a user file, or a built-in model's name")
        ->type_name("")
        ->required();
    check
        ->add_option("--against", a.against,
                     "the model the verdict is against: exit 1 when farther than --tolerance "
                     "off grazing, or any NaN, Inf or negative value")
        ->type_name(kModel);
    check
        ->add_option("--tolerance", a.tolerance,
                     std::string("the verdict's bound, in pi Lr/(rho E0), with --against only "
                                 "(default ") +
                         kDefaultTolerance + ")")
        ->type_name(kNumber);
    check->add_option("--markdown", a.markdown, "write the report as Markdown")->type_name(kPath);
    check->add_option("--json", a.json, "write every figure as JSON")->type_name(kPath);
    check
        ->add_option("--image", a.image,
                     "write the shader's row above the closest model's, their |difference| "
                     "and the plane-of-incidence plot (.png or .exr)")
        ->type_name(kPath);
    add_user_options(check, a.params);
    add_limit_options(check, a.limits);
    add_timeout_option(check, a.timeout);
    check->add_flag("--beyond-domain", a.beyond_domain,
                    "with --against: count the extreme regions' probes beyond onlab's domain "
                    "(sigma > 1e6, which render, eval and scene files refuse) in the verdict; "
                    "without it they are reported apart and cannot fail it");
    check->add_flag("--no-cost", a.no_cost,
                    "skip the timing (item 8): the report's bytes then repeat run to run");
    check->add_option("--glsl-dir", a.glsl_dir, "onlab's shader directory")->type_name("DIR");
    check->add_option("--platform", a.platform, "headless GL: osmesa (default) or egl")
        ->type_name("osmesa|egl");
    return check;
}

} // namespace onlab
