// The options of user models (file:PATH) shared by every subcommand that takes one: --param, and
// the files loaded and checked before any work, so that a bad one is refused with nothing written.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "brdf/models.h"
#include "user/user_shader.h"

namespace onlab {

// --param NAME=VALUE, repeatable, into `raw` (parsed by user_params()).
void add_user_options(CLI::App* sub, std::vector<std::string>& raw);
// The same, and the bounds of cli/limit_options.h (--max-source-size, --max-include-depth,
// --compile-timeout, --eval-timeout, --memory-limit) into `limits`, and --timeout into `timeout`
// unless null (the window's: a window is not ended after N seconds). Memory and the whole run are
// bounded in the child process that a user model's work runs in (cli/user_child.h).
void add_user_options(CLI::App* sub, std::vector<std::string>& raw, UserLimits& limits,
                      double* timeout);

// The --param values; throws UsageError for a malformed one.
UserParams user_params(const std::vector<std::string>& raw);

// Every user model of `models` loaded and checked, and the params checked against them (an
// unknown name, a value out of its range): throws UsageError naming the file or the --param.
std::vector<UserShader> load_user_models(const std::vector<Model>& models, const UserParams& params,
                                         const UserLimits& limits = {});

// --report's lines for the user models: "file:PATH: files PATH, lib/a.glsl; params k=0.5".
std::vector<std::string> user_report_lines(const std::vector<UserShader>& shaders,
                                           const UserParams& params);

} // namespace onlab
