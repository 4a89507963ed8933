// --param and the loading of user models before any work.
#include "cli/user_options.h"

#include "cli/limit_options.h"

namespace onlab {

void add_user_options(CLI::App* sub, std::vector<std::string>& raw, UserLimits& limits,
                      double* timeout)
{
    add_user_options(sub, raw);
    add_limit_options(sub, limits);
    if (timeout)
        add_timeout_option(sub, *timeout);
}

void add_user_options(CLI::App* sub, std::vector<std::string>& raw)
{
    sub->add_option("--param", raw,
                    "NAME=VALUE: a user shader's @param uniform (file:PATH models; repeatable; "
                    "default: the declared one)")
        ->type_name("NAME=VALUE")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->take_all();
}

UserParams user_params(const std::vector<std::string>& raw)
{
    UserParams params;
    for (const std::string& text : raw)
        parse_user_param(text, params);
    return params;
}

std::vector<UserShader> load_user_models(const std::vector<Model>& models, const UserParams& params,
                                         const UserLimits& limits)
{
    std::vector<UserShader> shaders;
    for (const Model& m : models)
        if (m.is_user())
            shaders.push_back(load_user_shader(m.user_file, limits));
    check_user_params(shaders, params);
    return shaders;
}

std::vector<std::string> user_report_lines(const std::vector<UserShader>& shaders,
                                           const UserParams& params)
{
    std::vector<std::string> lines;
    for (const UserShader& s : shaders) {
        std::string files; // the names escaped: a line of the log, as every message is
        for (size_t id = 0; id < s.source.files.size(); ++id)
            files += (files.empty() ? "" : ", ") + s.source.display_name(id);
        lines.push_back("file:" + s.source.display_name(0) + ": files " + files + "; params " +
                        describe_user_params(s, params));
    }
    return lines;
}

} // namespace onlab
