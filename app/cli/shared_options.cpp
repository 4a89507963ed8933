// The options several subcommands share.
#include "cli/shared_options.h"

#include "base/errors.h"
#include "base/files.h"
#include "base/parse.h"
#include "gl/shader_source.h"

namespace onlab {

platform::HeadlessPlatform headless_platform(const std::string& name)
{
    return name.empty() ? platform::default_platform()
                        : for_option("--platform", [&] { return platform::parse_platform(name); });
}

std::filesystem::path glsl_dir_or_default(const std::string& given)
{
    return given.empty() ? default_glsl_dir() : std::filesystem::path(given);
}

std::vector<Model> models_or_all(const std::string& list)
{
    if (list.empty())
        return all_models();
    return for_option("--models", [&] { return parse_model_list(list); });
}

void check_output_paths(std::initializer_list<OutputOption> outputs)
{
    const auto same = [](const std::string& a, const std::string& b) {
        return a == b || (a != "-" && b != "-" &&
                          std::filesystem::absolute(a).lexically_normal() ==
                              std::filesystem::absolute(b).lexically_normal());
    };
    for (auto o = outputs.begin(); o != outputs.end(); ++o) {
        if (o->path.empty())
            continue;
        check_output_path(o->path);
        for (auto e = outputs.begin(); e != o; ++e)
            if (!e->path.empty() && same(e->path, o->path))
                throw UsageError(std::string(e->option) + " and " + o->option + " both '" +
                                 printable(o->path) + "': " +
                                 (o->path == "-" ? "standard output takes one of them"
                                                 : "each output needs a file of its own"));
    }
}

void stage_if_given(Outputs& outputs, const std::string& path, const std::string& text)
{
    if (!path.empty())
        outputs.stage(path, text);
}

void stage_report(Outputs& outputs, const std::string& text)
{
    if (!outputs.has_standard_output())
        outputs.stage("-", text);
}

std::optional<Roughnesses> sigmas_or_roughness(const std::string& sigmas,
                                               const std::string& roughness, const char* what)
{
    if (!sigmas.empty() && !roughness.empty())
        throw UsageError(std::string("--sigmas and --roughness both given: ") + what +
                         " are one or the other");
    if (!sigmas.empty())
        return Roughnesses{parse_sigmas("--sigmas", sigmas), RoughnessUnit::sigma_rad};
    if (!roughness.empty())
        return Roughnesses{parse_roughness("--roughness", roughness), RoughnessUnit::r};
    return std::nullopt;
}

} // namespace onlab
