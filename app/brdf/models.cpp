// Model names, parsing and the clamped reference evaluation.
#include "brdf/models.h"

#include <cmath>

#include "base/errors.h"
#include "base/numbers.h"
#include "base/parse.h"
#include "brdf/eon.h"
#include "brdf/oren_nayar.h"

namespace onlab {

namespace brdf {
template Roughness<double> on_roughness(double);
template Roughness<float> on_roughness(float);
} // namespace brdf

namespace {

const char* base_name(ModelId id)
{
    switch (id) {
    case ModelId::lambert: return "lambert";
    case ModelId::on_full: return "on-full";
    case ModelId::on_full_l1: return "on-full-l1";
    case ModelId::on_simple: return "on-simple";
    case ModelId::on_simple_057: return "on-simple-057";
    case ModelId::chapter_full: return "chapter-full";
    case ModelId::chapter_simple: return "chapter-simple";
    case ModelId::unlit: return "unlit";
    case ModelId::fujii: return "fujii";
    case ModelId::eon: return "eon";
    case ModelId::eon_approx: return "eon-approx";
    case ModelId::user: return "file:";
    }
    return "?";
}

template <typename T>
T evaluate_t(const Model& m, const brdf::Vec3<T>& n, const brdf::Vec3<T>& l, const brdf::Vec3<T>& v,
             T sigma, T rho)
{
    using namespace brdf;
    const Roughness<T> r = on_roughness(sigma);
    T f = T(0);
    switch (m.id) {
    case ModelId::lambert: f = lambert(n, l, rho); break;
    case ModelId::on_full: f = on_full(n, l, v, r, rho); break;
    case ModelId::on_full_l1: f = on_full_l1(n, l, v, r, rho); break;
    case ModelId::on_simple: f = on_simple(n, l, v, r, rho, false); break;
    case ModelId::on_simple_057: f = on_simple(n, l, v, r, rho, true); break;
    case ModelId::chapter_full: f = chapter_full(n, l, v, sigma, rho); break;
    case ModelId::chapter_simple: f = chapter_simple(n, l, v, sigma, rho); break;
    case ModelId::unlit: f = rho / T(kPi); break;
    case ModelId::fujii: f = fujii(n, l, v, r, rho); break;
    case ModelId::eon: f = eon(n, l, v, r, rho, true); break;
    case ModelId::eon_approx: f = eon(n, l, v, r, rho, false); break;
    case ModelId::user: require_builtin({m}); break;
    }
    return clamp_nonnegative(f);
}

} // namespace

std::string Model::name() const
{
    if (id == ModelId::user)
        return "file:" + printable(user_file);
    return std::string(base_name(id)) + (lut ? "+lut" : "");
}

const std::vector<Model>& all_models()
{
    static const std::vector<Model> models = {
        {ModelId::lambert},
        {ModelId::on_full},
        {ModelId::on_full_l1},
        {ModelId::on_simple},
        {ModelId::on_simple_057},
        {ModelId::chapter_full},
        {ModelId::chapter_simple},
        {ModelId::fujii},
        {ModelId::eon},
        {ModelId::eon_approx},
        {ModelId::on_simple, true},
        {ModelId::on_simple_057, true},
        {ModelId::chapter_simple, true},
        {ModelId::on_full, true},
        {ModelId::on_full_l1, true},
    };
    return models;
}

Model parse_model(std::string_view name)
{
    constexpr std::string_view file_prefix = "file:";
    if (name.substr(0, file_prefix.size()) == file_prefix) {
        if (name.size() == file_prefix.size())
            throw UsageError("model 'file:' needs a path: file:PATH names a GLSL file with "
                             "user_brdf()");
        return {ModelId::user, false, std::string(name.substr(file_prefix.size()))};
    }
    for (const Model& m : all_models())
        if (m.name() == name)
            return m;
    if (name == "unlit")
        return {ModelId::unlit};
    std::vector<std::string> names{"unlit"};
    for (const Model& m : all_models())
        names.push_back(m.name());
    const std::string hint = did_you_mean(std::string(name), names);
    throw UsageError("unknown model '" + printable(std::string(name)) + "'" + hint + " (known: " +
                     join_names(all_models()) + "; or file:PATH for a shader of your own)");
}

std::vector<Model> parse_model_list(std::string_view list)
{
    std::vector<Model> out;
    size_t start = 0;
    while (true) {
        const size_t comma = list.find(',', start);
        try {
            out.push_back(parse_model(list.substr(start, comma - start)));
        } catch (const UsageError& e) {
            throw UsageError("'" + printable(std::string(list)) + "': " + e.what()); // which list
        }
        if (comma == std::string_view::npos)
            break;
        start = comma + 1;
    }
    return out;
}

std::string join_names(const std::vector<Model>& models)
{
    std::string s;
    for (const Model& m : models)
        s += (s.empty() ? "" : ",") + m.name();
    return s;
}

void require_builtin(const std::vector<Model>& models)
{
    for (const Model& m : models)
        if (m.is_user())
            throw UsageError("model '" + printable(m.name()) +
                             "' has no C++ reference: use --backend gl");
}

double evaluate(const Model& m, const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v,
                double sigma, double rho)
{
    return evaluate_t<double>(m, n, l, v, sigma, rho);
}

float evaluate(const Model& m, const glm::vec3& n, const glm::vec3& l, const glm::vec3& v,
               float sigma, float rho)
{
    return evaluate_t<float>(m, n, l, v, sigma, rho);
}

glm::dvec3 light_direction(double theta_i) { return {std::sin(theta_i), 0.0, std::cos(theta_i)}; }

glm::dvec3 view_direction(double theta_r, double phi)
{
    return {std::sin(theta_r) * std::cos(phi), std::sin(theta_r) * std::sin(phi),
            std::cos(theta_r)};
}

} // namespace onlab
