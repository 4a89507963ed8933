// The models by name: the names are part of the command line (eval --models, render --models).
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace onlab {

// The values are shared with glsl/brdf/dispatch.glsl (MODEL_*); the GL-against-C++ tests would
// show any mismatch as a wrong model.
enum class ModelId : int {
    lambert = 0,
    on_full = 1,
    on_full_l1 = 2,
    on_simple = 3,
    on_simple_057 = 4,
    chapter_full = 5,
    chapter_simple = 6,
    unlit = 7, // not a shading model: rho/pi everywhere, the benchmark's cost floor
    fujii = 8,
    eon = 9,
    eon_approx = 10,
    // A shader file of the user's (file:PATH): no C++ reference and no case in the uniform-switch
    // program, since user code is compiled only into programs of its own (user/user_shader.h).
    user = 11,
};

// The values of a user shader's @param uniforms, by name (the same name in every user model).
// Here, below both layers that hold them: the scene (GridScene) and the user layer (--param).
using UserParams = std::map<std::string, double>;

// A model as a row of the grid or a column of eval: which function, and whether its sin*tan
// factor comes from a lookup texture (the sphere shader's LUT switch).
struct Model {
    ModelId id;
    bool lut = false;
    std::string user_file; // ModelId::user: the PATH as given (file:PATH)

    // "on-full", "on-simple+lut", "file:PATH": the name every message, report, label and JSON
    // gives, PATH made printable (base/parse.h), since a file's name is the user's input; the
    // file itself is read by user_file.
    std::string name() const;
    bool operator==(const Model& o) const
    {
        return id == o.id && lut == o.lut && user_file == o.user_file;
    }
    bool operator!=(const Model& o) const { return !(*this == o); }
    bool is_user() const { return id == ModelId::user; }
    // The models whose angle factors can come from a table (the +lut variants): the simplified
    // ones' sin*tan, and the full model's four factors in one RGBA table (lut/full_lut.h).
    bool has_lut_mode() const
    {
        return id == ModelId::on_simple || id == ModelId::on_simple_057 ||
               id == ModelId::chapter_simple || id == ModelId::on_full || id == ModelId::on_full_l1;
    }
    // The chapter's shaders ported literally (chapter-full, chapter-simple and its +lut): their
    // mistakes kept, so they are exempt from the bounds the other models keep.
    bool is_chapter_port() const
    {
        return id == ModelId::chapter_full || id == ModelId::chapter_simple;
    }
    // The chapter's 512^2 [-1, 1] table (chapter-simple+lut) or onlab's sin*tan (on-simple's).
    bool uses_chapter_lut() const { return lut && id == ModelId::chapter_simple; }
    bool uses_onlab_lut() const
    {
        return lut && (id == ModelId::on_simple || id == ModelId::on_simple_057);
    }
    // The full model's RGBA table (on-full+lut, on-full-l1+lut).
    bool uses_full_lut() const
    {
        return lut && (id == ModelId::on_full || id == ModelId::on_full_l1);
    }
};

// Every model name, in the order eval prints them by default (unlit and user models are not
// among them).
const std::vector<Model>& all_models();
// Throws UsageError naming the bad name and listing the good ones. "file:PATH" is a user model
// (the file is read later, by user/user_shader.h); an empty PATH is refused.
Model parse_model(std::string_view name);
std::vector<Model> parse_model_list(std::string_view comma_separated);
std::string join_names(const std::vector<Model>& models);
// Throws UsageError naming the first user model: for paths that have only a C++ reference.
void require_builtin(const std::vector<Model>& models);

// The double-precision reference, clamped at 0 like every model: Lr/E0 in 1/sr. A +lut model's
// reference is the function its table approximates (the table's error shows in the GL backend).
// A user model has none: both overloads throw UsageError ("... use --backend gl").
double evaluate(const Model& m, const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v,
                double sigma, double rho);

// The C++ float path, mirroring the GLSL. A +lut model is its reference function here; its table
// is sampled by the overload in lut/lut_models.h.
float evaluate(const Model& m, const glm::vec3& n, const glm::vec3& l, const glm::vec3& v,
               float sigma, float rho);
// Clamp the sum, not the terms: L1 goes negative at grazing back-scatter for sigma > 0.66.
// A NaN stays a NaN (std::max would pass it or not by argument order), as in the GLSL.
template <typename T> T clamp_nonnegative(T f) { return f < T(0) ? T(0) : f; }

// Directions of eval's input convention: n = +z, l in the xz-plane, v at azimuth phi from it.
glm::dvec3 light_direction(double theta_i);
glm::dvec3 view_direction(double theta_r, double phi);

} // namespace onlab
