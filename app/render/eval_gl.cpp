// Float-framebuffer evaluation of the GLSL models.
#include "render/eval_gl.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "base/format.h"
#include "base/parse.h"
#include "base/watchdog.h"
#include "render/lut_texture.h"

namespace onlab {

namespace {

constexpr int kBatchWidth = 1024;
constexpr int kMaxBatchHeight = 1024;

gl::Object float_texture(int width, int height, const std::vector<float>& rgba)
{
    gl::Object t = gl::make_texture();
    glBindTexture(GL_TEXTURE_2D, t.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, rgba.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return t;
}

// What never changes in an evaluator's program: its samplers' texture units and, in a user's, the
// @param values. Set once, at construction.
void set_constant_uniforms(const gl::Program& program, const UserShader* user,
                           const UserParams& params, const std::vector<TableSpec>& tables)
{
    glUseProgram(program.get());
    glUniform1i(program.uniform("onlab_light_sigma"), 0);
    glUniform1i(program.uniform("onlab_view_rho"), 1);
    if (user)
        set_user_uniforms(program, *user, params);
    else
        for (size_t k = 0; k < tables.size(); ++k)
            glUniform1i(program.uniform(tables[k].sampler.c_str()), GLint(2 + k));
    glUseProgram(0);
}

} // namespace

GlEvaluator::GlEvaluator(const ShaderLibrary& library, const std::vector<Model>& models,
                         const EvalOptions& options)
    : models_(models), eval_seconds_(options.user_limits.eval_seconds),
      vao_(gl::make_vertex_array())
{
    std::vector<UserShader> loaded; // every file read and checked before any compiles
    for (const Model& m : models) {
        user_shaders_.push_back(m.is_user() ? std::make_unique<UserShader>(load_user_shader(
                                                  m.user_file, options.user_limits))
                                            : nullptr);
        if (m.is_user())
            loaded.push_back(*user_shaders_.back());
    }
    check_user_params(loaded, options.user_params);
    for (size_t m = 0; m < models.size(); ++m) {
        if (!user_shaders_[m]) {
            user_programs_.push_back(nullptr);
            continue;
        }
        // Under its compile limit (gl::Program's watchdog).
        user_programs_.push_back(
            std::make_unique<gl::Program>(library, "fullscreen.vert", "eval.frag",
                                          std::vector<std::string>{}, user_shaders_[m].get()));
        set_constant_uniforms(*user_programs_.back(), user_shaders_[m].get(), options.user_params,
                              {});
    }
    const std::vector<TableSpec> tables =
        options.tables.empty() ? product_tables(models, options.lut_size) : options.tables;
    if (std::any_of(models.begin(), models.end(), [](const Model& m) { return !m.is_user(); })) {
        program_ = std::make_unique<gl::Program>(library, "fullscreen.vert", "eval.frag");
        set_constant_uniforms(*program_, nullptr, {}, tables);
        model_at_ = program_->uniform("onlab_model");
        use_lut_at_ = program_->uniform("onlab_use_lut");
    }
    for (const TableSpec& spec : tables)
        tables_.push_back(upload_table(spec));
}

const UserShader* GlEvaluator::user_shader(size_t m) const { return user_shaders_.at(m).get(); }

// Model m into the bound framebuffer: its program (the built-ins' with its model switch), one
// triangle.
void GlEvaluator::draw_model(size_t m) const
{
    const gl::Program& program = user_programs_[m] ? *user_programs_[m] : *program_;
    glUseProgram(program.get());
    if (!user_programs_[m]) {
        glUniform1i(model_at_, static_cast<int>(models_[m].id));
        glUniform1i(use_lut_at_, models_[m].lut ? 1 : 0);
    }
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

std::vector<std::vector<float>> GlEvaluator::evaluate(const std::vector<EvalPoint>& points) const
{
    std::vector<std::vector<float>> result(models_.size(), std::vector<float>(points.size()));
    const size_t batch_size = static_cast<size_t>(kBatchWidth) * kMaxBatchHeight;

    glBindVertexArray(vao_.get());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);

    for (size_t first = 0; first < points.size(); first += batch_size) {
        const size_t count = std::min(batch_size, points.size() - first);
        const int width = static_cast<int>(std::min<size_t>(count, kBatchWidth));
        const int height = static_cast<int>((count + width - 1) / width);
        const size_t texels = static_cast<size_t>(width) * height;
        std::vector<float> light_sigma(4 * texels, 0.0f), view_rho(4 * texels, 0.0f);
        for (size_t k = 0; k < count; ++k) {
            const EvalPoint& p = points[first + k];
            float* a = &light_sigma[4 * k];
            float* b = &view_rho[4 * k];
            a[0] = float(p.l.x), a[1] = float(p.l.y), a[2] = float(p.l.z), a[3] = float(p.sigma);
            b[0] = float(p.v.x), b[1] = float(p.v.y), b[2] = float(p.v.z), b[3] = float(p.rho);
        }
        const gl::Object target = float_texture(width, height, std::vector<float>(4 * texels));
        const gl::Object in_a = float_texture(width, height, light_sigma);
        const gl::Object in_b = float_texture(width, height, view_rho);
        // Every unit is bound after every texture is created: creating one binds it to the
        // active unit, which would replace whatever that unit held.
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, in_a.get());
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, in_b.get());
        for (size_t k = 0; k < tables_.size(); ++k) {
            glActiveTexture(GLenum(GL_TEXTURE2 + k));
            glBindTexture(tables_[k].target, tables_[k].texture.get());
        }
        glActiveTexture(GL_TEXTURE0);

        const gl::Object fbo = gl::make_framebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.get(),
                               0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("the RGBA32F evaluation framebuffer is incomplete");
        glViewport(0, 0, width, height);

        std::vector<float> out(4 * texels);
        for (size_t m = 0; m < models_.size(); ++m) {
            {
                // The draw and its read-back (which waits for it) within --eval-timeout: a user's
                // endless loop ends the process in one line instead of hanging it.
                std::optional<Watchdog> dog;
                if (user_programs_[m])
                    dog.emplace(eval_seconds_,
                                printable(models_[m].name()) + ": one evaluation took over " +
                                    format_number(eval_seconds_) + " s (--eval-timeout)");
                glClearColor(0, 0, 0, 0);
                glClear(GL_COLOR_BUFFER_BIT);
                draw_model(m);
                glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, out.data());
            }
            // eval.frag's main writes alpha = 1 with every value: a pixel left at the clear's 0
            // (a user_brdf that discards) holds no value of the model's, and reads as NaN.
            for (size_t k = 0; k < count; ++k)
                result[m][first + k] = out[4 * k + 3] == 1.0f ? out[4 * k] : NAN;
        }
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        gl::check_error("evaluating the GLSL models");
    }
    return result;
}

} // namespace onlab
