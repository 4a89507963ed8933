// `onlab eval` (models at the angles of a CSV from stdin) and `onlab compare` (each model's error
// over the dense angle grid): the models evaluated in C++ double or in the GLSL.
#pragma once

#include <string>
#include <vector>

#include "base/isolate.h"
#include "base/parse.h"
#include "brdf/models.h"
#include "user/user_shader.h"

namespace onlab {

struct EvalArgs {
    std::string backend = "cpu", models, glsl_dir, lut_size = std::to_string(kDefaultLutSize);
    std::vector<std::string> params; // --param NAME=VALUE of user models
    UserLimits limits;               // --max-source-size, --eval-timeout, ... of user models
    // --timeout: a user model's child's wall clock (gl only)
    double timeout = kDefaultTimeoutSeconds;
};

struct CompareArgs {
    std::string models, reference = "on-full", backend = "cpu", glsl_dir;
    std::vector<std::string> params;
    UserLimits limits;
    // --timeout: a user model's child's wall clock (gl only)
    double timeout = kDefaultTimeoutSeconds;
};

// --backend cpu|gl of eval and compare.
enum class Backend { cpu, gl };
Backend parse_backend(const std::string& name);

// What eval and compare are asked for, checked before any work.
struct EvalJob {
    Backend backend;
    std::vector<Model> models;
    int lut_size;
    UserParams params; // checked against the user models' files (loaded once, before any work)
    UserLimits limits;
};
EvalJob eval_job(const EvalArgs& a);

struct CompareJob {
    Backend backend;
    std::vector<Model> models;
    Model reference;
    UserParams params;
    UserLimits limits;
    std::vector<UserShader> users; // the user models, loaded and checked before any work
};
CompareJob compare_job(const CompareArgs& a);

int run_eval(const EvalArgs& a, const std::string& platform_name);
int run_compare(const CompareArgs& a, const std::string& platform_name);

} // namespace onlab
