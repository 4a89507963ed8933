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

void check_output_paths(std::initializer_list<std::string> paths)
{
    for (const std::string& path : paths)
        if (!path.empty())
            check_output_path(path);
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
