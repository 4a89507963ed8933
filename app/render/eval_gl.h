// The GL backend of `onlab eval`: the real GLSL models evaluated one fragment per input in an
// RGBA32F framebuffer, so that the shaders can be checked against the C++ reference at any angles.
#pragma once

#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "base/parse.h"
#include "brdf/models.h"
#include "gl/gl.h"
#include "gl/shader_source.h"
#include "render/lut_texture.h"
#include "scene/frame_plan.h"
#include "user/user_shader.h"

namespace onlab {

// One evaluation: n = +z, unit l and v (rounded to float on the way to the GPU).
struct EvalPoint {
    glm::dvec3 l;
    glm::dvec3 v;
    double sigma;
    double rho;
};

// The points of rows of eval's angles (theta_i, theta_r, phi, sigma, rho: brdf's Angles, the CSV's
// rows) in its convention: n = +z, the light in the xz-plane, the view at azimuth phi from it.
template <typename Row> std::vector<EvalPoint> eval_points(const std::vector<Row>& rows)
{
    std::vector<EvalPoint> points;
    points.reserve(rows.size());
    for (const Row& r : rows)
        points.push_back(
            {light_direction(r.theta_i), view_direction(r.theta_r, r.phi), r.sigma, r.rho});
    return points;
}

struct EvalOptions {
    int lut_size = kDefaultLutSize; // onlab's table, built if a model needs it
    // The tables the models sample; empty: the product's for them (product_tables). A caller
    // that measures other tables (the LUT study) names its own.
    std::vector<TableSpec> tables;
    // User models (file:PATH): their @param values (the declared default where not given) and
    // the bounds their loading and running keep.
    UserParams user_params;
    UserLimits user_limits;
};

class GlEvaluator {
  public:
    // Needs a current GL 3.3 context; creates a LUT texture only for the LUT models asked for.
    // A user model is loaded (load_user_shader) and compiled into a program of its own; the
    // built-in models share one. Throws UsageError for a bad user file or --param.
    GlEvaluator(const ShaderLibrary& library, const std::vector<Model>& models,
                const EvalOptions& options = {});

    // result[m][k]: model m at point k (Lr/E0, 1/sr), a built-in one clamped at 0; a user's as
    // its user_brdf returned it, NaN, Inf and negative values kept.
    std::vector<std::vector<float>> evaluate(const std::vector<EvalPoint>& points) const;

    // Model m's loaded shader, or nullptr for a built-in model (--report names its files).
    const UserShader* user_shader(size_t m) const;

  private:
    void draw_model(size_t m) const;

    std::vector<Model> models_;
    std::unique_ptr<gl::Program> program_; // the built-in models', if any is asked for
    std::vector<std::unique_ptr<UserShader>> user_shaders_; // model index -> or nullptr
    std::vector<std::unique_ptr<gl::Program>> user_programs_;
    GLint model_at_ = -1, use_lut_at_ = -1; // the built-in program's model switch
    double eval_seconds_ = 0;
    gl::Object vao_;
    std::vector<LutTexture> tables_; // on units 2, 3, ... in the order the options name them
};

} // namespace onlab
