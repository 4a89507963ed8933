// The real GLSL, evaluated in an OSMesa RGBA32F framebuffer, against the C++ double reference,
// over a dense grid of angles that includes theta = 0 and 90 degrees and sigma from 0 to pi/2.
// Errors are in units of pi Lr / (rho E0), where Lambert at normal incidence is 1.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <sstream>

#include "base/numbers.h"
#include "brdf/angle_grid.h"
#include "brdf/models.h"
#include "gl/gl.h"
#include "platform/headless.h"
#include "render/eval_gl.h"
#include "support.h"

using namespace onlab;

namespace {

struct Worst {
    double error = 0;
    Angles at{};
    double gl = 0, ref = 0;
    int non_finite = 0, negative = 0;
    std::string describe() const
    {
        std::ostringstream s;
        s << "max |gl - ref| = " << error << " at theta_i=" << at.theta_i
          << " theta_r=" << at.theta_r << " phi=" << at.phi << " sigma=" << at.sigma
          << " rho=" << at.rho << " (gl " << gl << ", ref " << ref << "); non-finite " << non_finite
          << ", negative " << negative;
        return s.str();
    }
};

// The function a model's GL output is compared with: itself, or for a +lut model the model it
// tabulates (so that the table's error is what is measured).
Model own_reference(Model m) { return {m.id, false}; }

// Per model: [0] away from grazing, [1] near grazing (either direction beyond kGrazingDeg).
std::vector<std::array<Worst, 2>> measure(const std::vector<Model>& models,
                                          const std::vector<Angles>& grid)
{
    platform::HeadlessContext context;
    const ShaderLibrary library(test::glsl_dir());
    const GlEvaluator evaluator(library, models);
    std::vector<EvalPoint> points;
    for (const Angles& a : grid)
        points.push_back(
            {light_direction(a.theta_i), view_direction(a.theta_r, a.phi), a.sigma, a.rho});
    const auto values = evaluator.evaluate(points);
    std::vector<std::array<Worst, 2>> worst(models.size());
    for (size_t m = 0; m < models.size(); ++m) {
        for (size_t k = 0; k < grid.size(); ++k) {
            const double gl = values[m][k];
            const double ref = evaluate(own_reference(models[m]), {0, 0, 1}, points[k].l,
                                        points[k].v, grid[k].sigma, grid[k].rho);
            Worst& w = worst[m][near_grazing(grid[k])];
            if (!std::isfinite(gl)) {
                ++w.non_finite;
                continue;
            }
            w.negative += gl < 0;
            const double e = std::abs(gl - ref) * kPi / grid[k].rho;
            if (e > w.error)
                w = {e, grid[k], gl, ref, w.non_finite, w.negative};
        }
    }
    return worst;
}

// Bounds on max |gl - reference| in pi Lr/(rho E0), away from grazing (theta <= kGrazingDeg).
double bound_away_from_grazing(const Model& m)
{
    if (m.uses_onlab_lut())
        return 2.5e-3; // bilinear filtering of a 512^2 table: worst where alpha and beta swap
                       // (the diagonal kink) at 80 degrees, where 1/cos(beta) is steep
    if (m.uses_full_lut())
        return 2.5e-3; // the same, of the full model's 256^2 RGBA table (lut/full_lut.h)
    if (m.uses_chapter_lut())
        return 5e-3; // the same, plus the chapter's half-texel offset and its [-1, 1) domain
    if (m.is_chapter_port())
        return 1e-3; // literal acos(dot) in float: ~3e-4 rad of angle error near the normal,
                     // amplified by tan(beta) at 80 degrees
    return 1e-5;
}

} // namespace

TEST_SUITE("glsl_vs_reference")
{
    TEST_CASE("every model's GLSL matches its double reference over the dense grid")
    {
        const std::vector<Angles> grid = dense_angle_grid();
        const auto worst = measure(all_models(), grid);
        for (size_t m = 0; m < all_models().size(); ++m) {
            const Model& model = all_models()[m];
            CAPTURE(model.name());
            MESSAGE(model.name() << " (theta <= " << kGrazingDeg
                                 << "): " << worst[m][0].describe());
            MESSAGE(model.name() << " (grazing): " << worst[m][1].describe());
            CHECK(worst[m][0].error <= bound_away_from_grazing(model));
            if (!model.lut && !model.is_chapter_port()) {
                // The exact models keep the bound at grazing too, 90 degrees included.
                CHECK(worst[m][1].error <= 1e-5);
            }
            if (!model.is_chapter_port()) { // the literal ports may break (measured elsewhere)
                for (const Worst& w : worst[m]) {
                    CHECK(w.non_finite == 0);
                    CHECK(w.negative == 0);
                }
            }
        }
    }

    TEST_CASE("the C++ float path is finite, non-negative and close to the double reference")
    {
        const std::vector<Angles> grid = dense_angle_grid();
        for (const Model& model : all_models()) {
            if (model.lut || model.is_chapter_port())
                continue;
            CAPTURE(model.name());
            double worst = 0;
            int bad = 0;
            for (const Angles& a : grid) {
                const glm::dvec3 l = light_direction(a.theta_i),
                                 v = view_direction(a.theta_r, a.phi);
                const float f = evaluate(model, glm::vec3(0, 0, 1), glm::vec3(l), glm::vec3(v),
                                         float(a.sigma), float(a.rho));
                const double d = evaluate(model, {0, 0, 1}, l, v, a.sigma, a.rho);
                bad += !std::isfinite(f) || f < 0;
                worst = std::max(worst, std::abs(f - d) * kPi / a.rho);
            }
            MESSAGE(model.name() << ": C++ float max |float - double| = " << worst);
            CHECK(bad == 0);
            CHECK(worst <= 1e-5);
        }
    }

    TEST_CASE("the GLSL's on_angle is atan2 of its float inputs to 2.5e-7 rad over [0, pi/2]")
    {
        // The real glsl/brdf/oren_nayar.glsl, with a fragment shader beside it that writes
        // on_angle(sin, cos) of 65536 angles, and the sine and cosine it used; the reference is
        // double atan2 of those floats, so the GL's own sin and cos do not matter.
        const test::TempDir dir("glsl_angle");
        std::filesystem::copy(test::glsl_dir(), dir.path(),
                              std::filesystem::copy_options::recursive);
        test::write_file(dir / "angle.frag",
                         "#version 330 core\n#include \"brdf/oren_nayar.glsl\"\nout vec4 o;\n"
                         "void main() {\n  ivec2 p = ivec2(gl_FragCoord.xy);\n"
                         "  float t = float(p.y * 256 + p.x) / 65535.0 * (0.5 * PI);\n"
                         "  float s = max(sin(t), 0.0), c = max(cos(t), 0.0);\n"
                         "  if (p.x + p.y == 0) { s = 0.0; c = 1.0; }\n"
                         "  if (p.x == 255 && p.y == 255) { s = 1.0; c = 0.0; }\n"
                         "  o = vec4(on_angle(s, c), s, c, 1.0);\n}\n");
        platform::HeadlessContext context;
        const gl::Program program(ShaderLibrary(dir.path()), "fullscreen.vert", "angle.frag");
        const gl::Object texture = gl::make_texture(), fbo = gl::make_framebuffer(),
                         vao = gl::make_vertex_array();
        glBindTexture(GL_TEXTURE_2D, texture.get());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 256, 256, 0, GL_RGBA, GL_FLOAT, nullptr);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture.get(),
                               0);
        glViewport(0, 0, 256, 256);
        glUseProgram(program.get());
        glBindVertexArray(vao.get());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        std::vector<float> out(256 * 256 * 4);
        glReadPixels(0, 0, 256, 256, GL_RGBA, GL_FLOAT, out.data());
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        gl::check_error("on_angle's frame");
        double worst = 0;
        for (size_t i = 0; i < out.size(); i += 4)
            worst = std::max(worst,
                             std::abs(out[i] - std::atan2(double(out[i + 1]), double(out[i + 2]))));
        MESSAGE("max |on_angle - atan2| = " << worst << " rad");
        CHECK(worst <= 2.5e-7); // the bound brdf/oren_nayar.h's on_angle states
        CHECK(out[0] == 0.0f);  // theta = 0 exactly
        CHECK(out.end()[-4] == doctest::Approx(kPi / 2).epsilon(1e-7)); // and pi/2
    }
}
