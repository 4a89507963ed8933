// The options several subcommands share (--platform, --glsl-dir, --models, output paths): one
// reading of each, so that every subcommand says the same thing about the same bad value.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "base/files.h"
#include "brdf/models.h"
#include "brdf/roughness_units.h"
#include "platform/headless.h"

namespace onlab {

// --platform osmesa|egl: the headless GL platform of this run; ONLAB_PLATFORM's, or OSMesa, when
// not given. Every context of the run is made on it and handed to what draws or measures.
platform::HeadlessPlatform headless_platform(const std::string& name);

// --glsl-dir: the shaders of default_glsl_dir() (the source tree's, or the installed ones) unless
// given.
std::filesystem::path glsl_dir_or_default(const std::string& given);

// --models of eval, compare, bench and stability: every model unless given.
std::vector<Model> models_or_all(const std::string& list);

// --sigmas or --roughness (r, docs/roughness.md), never both: the sigmas given, in radians, and
// the unit they were given in; nullopt when neither was. `what` names what they are in the
// refusal of both ("the columns", "the curves").
struct Roughnesses {
    std::vector<double> sigmas;
    RoughnessUnit unit = RoughnessUnit::sigma_rad;
};
std::optional<Roughnesses> sigmas_or_roughness(const std::string& sigmas,
                                               const std::string& roughness, const char* what);

// The outputs of one run, each named by its option ({"--json", path}; an empty path is not
// asked for), checked before the work, not after it: every path as check_output_path checks it
// (base/files.h), no two of them the same file, and at most one of them "-" (standard output).
struct OutputOption {
    const char* option;
    std::string path;
};
void check_output_paths(std::initializer_list<OutputOption> outputs);

// Stages `text` for `path` unless it is empty (the option not given).
void stage_if_given(Outputs& outputs, const std::string& path, const std::string& text);

// What a command prints on standard output as its report, unless an output took it with "-":
// then that output alone is there (a JSON on "-" stays one JSON document).
void stage_report(Outputs& outputs, const std::string& text);

} // namespace onlab
