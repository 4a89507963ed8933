// Numerical stability at the extremes: every model finite, non-negative and within stated bounds
// of the double reference where the formulas break down, on the C++ float path and in the GLSL.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include <OpenImageIO/imagebuf.h>

#include "brdf/angle_grid.h"
#include "brdf/error_units.h"
#include "brdf/models.h"
#include "lut/lut_models.h"
#include "platform/headless.h"
#include "render/eval_gl.h"
#include "studies/stability.h"
#include "support.h"

using namespace onlab;
namespace OIIO = OIIO_NAMESPACE;

namespace {

// The stated bound on max |model - reference| in pi Lr/(rho E0), per zone.
double bound(const Model& m, Zone zone)
{
    if (!m.lut)
        return 1e-5; // the exact forms: float rounding of the inputs and of atan/sqrt only
    if (zone == Zone::away)
        return 2.5e-3; // bilinear filtering of the 512^2 sin*tan table or the 256^2 RGBA one
                       // (worst at the alpha/beta kink)
    // Near the singular corner (both cosines -> 0) the table holds ~1/cos, which bilinear
    // filtering cannot follow within a texel of 0; the product with cos_i stays below 1 anyway.
    return 0.5;
}

} // namespace

TEST_SUITE("stability")
{
    TEST_CASE("every model but the chapter's literal ports is finite, >= 0 and within its bound")
    {
        const std::vector<Model> models = all_models();
        const StabilityReport r =
            measure_stability(platform::HeadlessContext(), ShaderLibrary(test::glsl_dir()), models);
        for (size_t m = 0; m < models.size(); ++m) {
            if (models[m].is_chapter_port())
                continue; // measured, not bounded: their breakdowns are the report's lesson
            for (size_t g = 0; g < r.regions.size(); ++g) {
                for (Zone z : {Zone::away, Zone::grazing}) {
                    CAPTURE(models[m].name());
                    CAPTURE(r.regions[g].name);
                    CAPTURE(z);
                    for (const StabilityCell* c :
                         {&r.cpu_float[m][g].zone[z], &r.gl[m][g].zone[z]}) {
                        CHECK(c->non_finite == 0);
                        CHECK(c->negative == 0);
                        CHECK(c->max_abs <= bound(models[m], z));
                    }
                }
            }
        }
    }

    TEST_CASE("the report sees where the chapter's code breaks")
    {
        // acos of a dot product a few ULP above 1 is NaN in C++ float (glibc acosf); llvmpipe's
        // acos returns 0 there instead, so the GLSL shows it as a wrong value, not a NaN.
        const StabilityReport r =
            measure_stability(platform::HeadlessContext(), ShaderLibrary(test::glsl_dir()),
                              {parse_model("chapter-full")});
        size_t ulp = 0;
        while (r.regions[ulp].name.find("ULP") == std::string::npos)
            ++ulp;
        CHECK(r.cpu_float[0][ulp].zone[Zone::away].non_finite > 0);
        CHECK(r.gl[0][ulp].zone[Zone::away].max_abs > 0.1);
    }

    TEST_CASE("sigma = 0 equals Lambert to the last bit, in C++ float and in the GLSL")
    {
        std::vector<EvalPoint> points;
        for (const Angles& a : dense_angle_grid())
            if (a.sigma == 0)
                points.push_back(
                    {light_direction(a.theta_i), view_direction(a.theta_r, a.phi), 0.0, a.rho});
        std::vector<Model> models;
        for (const Model& m : all_models())
            if (!m.is_chapter_port())
                models.push_back(m);
        platform::HeadlessContext context;
        const auto gl = GlEvaluator(ShaderLibrary(test::glsl_dir()), models).evaluate(points);
        const SinTanLut lut = make_onlab_lut(512);
        const FullLut full = make_full_lut();
        for (size_t m = 0; m < models.size(); ++m) {
            CAPTURE(models[m].name());
            REQUIRE(models[0].id ==
                    ModelId::lambert); // gl[0] is the Lambert every model must equal
            size_t cpu_diff = 0, gl_diff = 0;
            for (size_t k = 0; k < points.size(); ++k) {
                const glm::vec3 n(0, 0, 1), l(points[k].l), v(points[k].v);
                const float rho = float(points[k].rho);
                const float lam = evaluate(parse_model("lambert"), n, l, v, 0.0f, rho);
                cpu_diff += evaluate(models[m], n, l, v, 0.0f, rho, {&lut, nullptr, &full}) != lam;
                gl_diff += std::memcmp(&gl[m][k], &gl[0][k], sizeof(float)) != 0;
            }
            CHECK(cpu_diff == 0);
            CHECK(gl_diff == 0);
        }
    }

    TEST_CASE("the C++ float path samples the tables as the GPU does")
    {
        std::vector<EvalPoint> points;
        for (const Angles& a : dense_angle_grid())
            points.push_back(
                {light_direction(a.theta_i), view_direction(a.theta_r, a.phi), a.sigma, a.rho});
        const std::vector<Model> models =
            parse_model_list("on-simple+lut,chapter-simple+lut,on-full+lut,on-full-l1+lut");
        platform::HeadlessContext context;
        const auto gl = GlEvaluator(ShaderLibrary(test::glsl_dir()), models).evaluate(points);
        const SinTanLut onlab_lut = make_onlab_lut(512), chapter_lut = make_chapter_lut();
        const FullLut full_lut = make_full_lut();
        for (size_t m = 0; m < models.size(); ++m) {
            double worst = 0;
            for (size_t k = 0; k < points.size(); ++k) {
                const float f =
                    evaluate(models[m], {0, 0, 1}, glm::vec3(points[k].l), glm::vec3(points[k].v),
                             float(points[k].sigma), float(points[k].rho),
                             {&onlab_lut, &chapter_lut, &full_lut});
                worst = std::max(worst, error_units(f, gl[m][k], points[k].rho));
            }
            MESSAGE(models[m].name() << ": max |C++ float - GLSL| = " << worst);
            // Same texels, same weights: only float rounding differs.
            CHECK(worst < 1e-6);
        }
    }

    TEST_CASE("a NaN or Inf input stays in its own fragment")
    {
        std::vector<EvalPoint> clean, poisoned;
        const double nan = std::nan(""), inf = INFINITY;
        for (int k = 0; k < 64; ++k) {
            const EvalPoint p{light_direction(k * 0.02), view_direction(k * 0.023, k * 0.1),
                              0.05 * k, 0.8};
            clean.push_back(p);
            poisoned.push_back(p);
            poisoned.push_back({{nan, 0, nan}, p.v, p.sigma, p.rho});
            poisoned.push_back({p.l, p.v, inf, p.rho});
            poisoned.push_back({p.l, {inf, 0, 1}, nan, nan});
        }
        platform::HeadlessContext context;
        const GlEvaluator evaluator(ShaderLibrary(test::glsl_dir()), all_models());
        const auto a = evaluator.evaluate(clean), b = evaluator.evaluate(poisoned);
        for (size_t m = 0; m < all_models().size(); ++m)
            for (size_t k = 0; k < clean.size(); ++k)
                CHECK(std::memcmp(&a[m][k], &b[m][4 * k], sizeof(float)) == 0);
    }

    TEST_CASE("a render at the extremes has no non-finite and no negative pixel")
    {
        // Light at 89.9 deg, sigma alternating 0 and pi/2, 16 x 9 small spheres: a frame of
        // silhouettes and terminators, every sphere seen along its centre normal.
        const test::TempDir dir("extreme_render");
        std::string sigmas;
        for (int i = 0; i < 16; ++i)
            sigmas += std::string(i ? "," : "") + (i % 2 ? "1.5707963" : "0");
        const auto count_bad = [&](const std::string& models, const std::string& name) {
            const test::RunResult r =
                test::run_onlab({"render", "--out", (dir / name).string(), "--size", "640x360",
                                 "--models", models, "--sigmas", sigmas, "--light", "89.9,30"});
            REQUIRE_MESSAGE(r.exit_code == 0, r.err);
            OIIO::ImageBuf img((dir / name).string());
            REQUIRE(img.read(0, 0, true, OIIO::TypeDesc::FLOAT));
            size_t non_finite = 0, negative = 0;
            std::vector<float> px(size_t(img.spec().width) * img.spec().height * 3);
            img.get_pixels(img.roi(), OIIO::TypeDesc::FLOAT, px.data());
            for (float v : px) {
                non_finite += !std::isfinite(v);
                negative += v < 0;
            }
            return std::make_pair(non_finite, negative);
        };
        std::vector<Model> guarded, ports;
        for (const Model& m : all_models())
            (m.is_chapter_port() ? ports : guarded).push_back(m);
        const auto onlab_models = count_bad(join_names(guarded), "onlab.exr");
        CHECK(onlab_models.first == 0);
        CHECK(onlab_models.second == 0);
        const auto chapter = count_bad(join_names(ports), "chapter.exr");
        MESSAGE("chapter ports at the extremes: " << chapter.first << " non-finite, "
                                                  << chapter.second << " negative pixels");
    }
}
