// User models (file:PATH) through the GL evaluator: copies of onlab's models as user files agree
// with the built-ins (themselves tested against the C++ double reference in test_eval_gl.cpp),
// parameters reach the shader, user values are not clamped; and the GL albedo agrees with the CPU.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include "base/numbers.h"
#include "brdf/albedo.h"
#include "brdf/angle_grid.h"
#include "brdf/models.h"
#include "platform/headless.h"
#include "render/eval_gl.h"
#include "support.h"
#include "usage_error.h"

using namespace onlab;
namespace fs = std::filesystem;

namespace {

Model user_model(const std::string& name)
{
    return parse_model("file:" + (test::source_dir() / "tests/data/user" / name).string());
}

} // namespace

TEST_SUITE("user models")
{
    TEST_CASE("onlab's models as user files come within 1e-6 of the built-ins on the dense grid")
    {
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        const std::vector<Angles> grid = dense_angle_grid();
        const std::vector<EvalPoint> points = eval_points(grid);
        const std::vector<std::pair<Model, std::string>> pairs = {
            {{ModelId::lambert}, "lambert.glsl"},
            {{ModelId::on_full}, "on-full.glsl"},
            {{ModelId::on_simple}, "on-simple.glsl"},
            {{ModelId::eon}, "eon.glsl"}};
        std::vector<Model> models;
        for (const auto& [builtin, file] : pairs) {
            models.push_back(builtin);
            models.push_back(user_model(file));
        }
        const GlEvaluator evaluator(library, models);
        const auto values = evaluator.evaluate(points);
        for (size_t p = 0; p < pairs.size(); ++p) {
            CAPTURE(pairs[p].second);
            const std::vector<float>& builtin = values[2 * p];
            const std::vector<float>& user = values[2 * p + 1];
            double worst = 0;
            size_t non_finite = 0;
            for (size_t k = 0; k < grid.size(); ++k) {
                non_finite += !std::isfinite(user[k]);
                // pi Lr/(rho E0): Lambert at normal incidence is 1.
                worst = std::max(worst, std::abs(double(user[k]) - builtin[k]) * kPi / grid[k].rho);
            }
            MESSAGE(pairs[p].second << ": max |user - built-in| = " << worst);
            CHECK(non_finite == 0);
            CHECK(worst <= 1e-6);
        }
        REQUIRE(evaluator.user_shader(1) != nullptr);
        CHECK(evaluator.user_shader(0) == nullptr);
        CHECK(evaluator.user_shader(1)->source.files.size() == 2); // lambert.glsl, lib/oren_nayar
    }

    TEST_CASE("a user's macros come after onlab's main: it is not rewritten")
    {
        const test::TempDir dir("user_macros");
        // Each name is one of eval.frag's (its locals, main, a builtin it calls, an old output).
        test::write_file(
            dir / "macros.glsl",
            "#define p 2.0\n#define a x\n#define b y\n#define f z\n#define main nothing\n"
            "#define o_value y\n#define texelFetch(s, q, l) vec4(0.0)\n#define PI_ 3.14159265\n"
            "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
            "{\n    return rho / PI_ * max(dot(n, l), 0.0);\n}\n");
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        const GlEvaluator evaluator(
            library, {{ModelId::lambert}, parse_model("file:" + (dir / "macros.glsl").string())});
        REQUIRE(evaluator.user_shader(1) != nullptr);
        const auto v = evaluator.evaluate(
            {{{0.6, 0, 0.8}, {0, 0, 1}, 0.5, 0.8}, {{0, 0.28, 0.96}, {0.6, 0, 0.8}, 1.0, 0.4}});
        for (size_t k = 0; k < 2; ++k) {
            CHECK(v[0][k] > 0.0f); // lambert: rho cos(theta_i) / pi, an independent figure
            CHECK(v[1][k] == doctest::Approx(v[0][k]).epsilon(1e-6));
        }
        CHECK(v[0][0] == doctest::Approx(0.8 * 0.8 / kPi).epsilon(1e-6));
    }

    TEST_CASE("a user model's values are its own: negative, infinite and NaN kept, not clamped")
    {
        const test::TempDir dir("user_unclamped");
        // l.x < 0 gives -1, l.x > 0.5 gives +inf (1/0 of a uniform-free zero), otherwise NaN.
        test::write_file(dir / "raw.glsl",
                         "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n{\n"
                         "    float zero = sigma - sigma;\n"
                         "    if (l.x < 0.0) return vec3(-1.0);\n"
                         "    if (l.x > 0.5) return vec3(1.0 / zero);\n"
                         "    return vec3(sqrt(zero - 1.0));\n}\n");
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        const GlEvaluator evaluator(library, {parse_model("file:" + (dir / "raw.glsl").string())});
        const auto v = evaluator.evaluate({{{-0.6, 0, 0.8}, {0, 0, 1}, 0.5, 1},
                                           {{0.6, 0, 0.8}, {0, 0, 1}, 0.5, 1},
                                           {{0.3, 0, 0.95}, {0, 0, 1}, 0.5, 1}});
        CHECK(v[0][0] == -1.0f);
        CHECK(std::isinf(v[0][1]));
        CHECK(std::isnan(v[0][2]));
    }

    TEST_CASE("@param uniforms: the declared default, or the --param value, reach the shader")
    {
        const test::TempDir dir("user_param_values");
        test::write_file(dir / "k.glsl",
                         "uniform float k; // @param(0, 4, 0.5)\n"
                         "uniform float unused; // @param(0, 1, 1) optimised out: harmless\n"
                         "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                         "{\n    return vec3(k) * rho;\n}\n");
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        const Model m = parse_model("file:" + (dir / "k.glsl").string());
        const std::vector<EvalPoint> point = {{{0, 0, 1}, {0, 0, 1}, 0.5, 0.5}};
        CHECK(GlEvaluator(library, {m}).evaluate(point)[0][0] == 0.25f);
        EvalOptions options;
        options.user_params = {{"k", 3}};
        CHECK(GlEvaluator(library, {m}, options).evaluate(point)[0][0] == 1.5f);
        options.user_params = {{"k", 5}};
        CHECK(test::usage_error([&] {
                  GlEvaluator(library, {m}, options);
              }).find("outside [0, 4]") != std::string::npos);
        // Two user models, one program each: both evaluated beside a built-in.
        const auto both = GlEvaluator(library, {m, {ModelId::lambert}, user_model("lambert.glsl")})
                              .evaluate(point);
        CHECK(both[0][0] == 0.25f);
        CHECK(both[1][0] == doctest::Approx(0.5 / kPi).epsilon(1e-6));
        CHECK(both[2][0] == both[1][0]);
    }

    TEST_CASE("the GL albedo (one quadrature, batched) agrees with the CPU's to float precision")
    {
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        double worst = 0;
        for (const Model& m : all_models()) {
            if (m.lut)
                continue; // a table's error is no quadrature's
            const GlEvaluator evaluator(library, {m});
            for (double sigma : {0.0, 0.5, 1.2})
                for (double theta : {0.0, 0.7, 1.5}) {
                    const double cpu = directional_albedo(m, theta, sigma, 1.0).value;
                    const double gl =
                        directional_albedo_batched(
                            [&](const std::vector<std::pair<glm::dvec3, glm::dvec3>>& lv) {
                                std::vector<EvalPoint> points;
                                for (const auto& [l, v] : lv)
                                    points.push_back({l, v, sigma, 1.0});
                                const auto f = evaluator.evaluate(points)[0];
                                return std::vector<double>(f.begin(), f.end());
                            },
                            theta)
                            .value;
                    CAPTURE(m.name());
                    CAPTURE(sigma);
                    CAPTURE(theta);
                    // The chapter's literal ports break at grazing in float (their lesson).
                    if (!m.is_chapter_port())
                        CHECK(std::abs(gl - cpu) <= 1e-6);
                    worst = std::max(worst, m.is_chapter_port() ? 0 : std::abs(gl - cpu));
                }
        }
        MESSAGE("max |E_gl - E_cpu| over the built-in models = " << worst);
    }
}
