// `onlab check PATH`: one shader's report against the paper's models (studies/check.h), its
// Markdown, JSON and image written by this process from what the GL work (check_work) returns,
// and a verdict for CI with --against and --tolerance.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "base/isolate.h"
#include "brdf/models.h"
#include "user/user_shader.h"

namespace onlab {

constexpr const char* kDefaultTolerance = "1e-3"; // --tolerance's, with --against

struct CheckArgs {
    std::string path, against, markdown, json, image, glsl_dir;
    std::string tolerance;           // empty: not given (kDefaultTolerance with --against)
    std::vector<std::string> params; // NAME=VALUE, repeatable
    UserLimits limits;               // --max-source-size ... --memory-limit (cli/limit_options.h)
    // --timeout: the whole measurement's wall clock, in its child
    double timeout = kDefaultTimeoutSeconds;
    bool no_cost = false;
    std::string platform;       // this subcommand's --platform ("": the default)
    bool beyond_domain = false; // --beyond-domain: probes beyond sigma <= 1e6 count in the verdict
};

// The checked options.
struct CheckJob {
    Model model;
    std::optional<Model> against;
    std::optional<double> tolerance; // with against only
    UserParams params;               // --param, checked against the shader's declarations
    std::string markdown, json, image, glsl_dir, platform;
    bool cost = true;
    UserLimits limits;
    double timeout_seconds = kDefaultTimeoutSeconds;
    bool beyond_domain = false; // with against only
};
CheckJob check_job(const CheckArgs& a);

// Every GL step of the check (context, compile, evaluations, timing, renders), its results
// serialized: what a forked child returns to the parent, which creates no GL context.
std::string check_work(const CheckJob& job);

// What check_work returned, read back.
struct CheckResult {
    std::string markdown, json;
    int verdict = -1;   // -1: none asked, 0: fail, 1: pass
    std::string reason; // a fail's, one line (studies/check.h, CheckVerdict)
    int image_width = 0, image_height = 0;
    std::vector<float> image_rgb; // linear RGB, top row first; empty without --image
};
std::string serialize(const CheckResult& r);
CheckResult deserialize_check(const std::string& bytes);

CLI::App* add_check(CLI::App& app, CheckArgs& a);
int run_check(const CheckArgs& a);

} // namespace onlab
