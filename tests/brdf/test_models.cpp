// The C++ double reference against numbers it cannot share a misreading with: values computed
// independently from the paper's equations, and the paper's equations transcribed here in
// spherical coordinates (the reference itself is written in vectors).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "base/numbers.h"
#include "brdf/models.h"
#include "brdf/oren_nayar.h"
#include "support.h"
#include "usage_error.h"

using namespace onlab;

namespace {

double eval(const char* model, double ti, double tr, double phi, double sigma, double rho)
{
    return evaluate(parse_model(model), {0, 0, 1}, light_direction(ti), view_direction(tr, phi),
                    sigma, rho);
}

// ---- The paper, transcribed in its own variables (independent of the vector form) ----------

double paper_l1(double ti, double tr, double phi, double s, double rho)
{
    const double a = std::max(ti, tr), b = std::min(ti, tr), s2 = s * s;
    const double c1 = 1 - 0.5 * s2 / (s2 + 0.33);
    const double c2 = std::cos(phi) >= 0
                          ? 0.45 * s2 / (s2 + 0.09) * std::sin(a)
                          : 0.45 * s2 / (s2 + 0.09) * (std::sin(a) - std::pow(2 * b / kPi, 3));
    const double c3 = 0.125 * s2 / (s2 + 0.09) * std::pow(4 * a * b / (kPi * kPi), 2);
    return rho / kPi * std::cos(ti) *
           (c1 + std::cos(phi) * c2 * std::tan(b) +
            (1 - std::abs(std::cos(phi))) * c3 * std::tan((a + b) / 2));
}

double paper_l2(double ti, double tr, double phi, double s, double rho)
{
    const double b = std::min(ti, tr), s2 = s * s;
    return 0.17 * rho * rho / kPi * std::cos(ti) * s2 / (s2 + 0.13) *
           (1 - std::cos(phi) * std::pow(2 * b / kPi, 2));
}

double paper_simple(double ti, double tr, double phi, double s, double rho, double k)
{
    const double a = std::max(ti, tr), b = std::min(ti, tr), s2 = s * s;
    const double A = 1 - 0.5 * s2 / (s2 + k), B = 0.45 * s2 / (s2 + 0.09);
    return rho / kPi * std::cos(ti) *
           (A + B * std::max(0.0, std::cos(phi)) * std::sin(a) * std::tan(b));
}

} // namespace

TEST_SUITE("reference")
{
    TEST_CASE("the reference reproduces the independent values")
    {
        // The file's 16 rows, each with the five models' values: a file cut short fails here.
        const std::vector<test::ReferenceRow> rows = test::reference_values();
        REQUIRE(rows.size() == 16);
        for (const test::ReferenceRow& r : rows) {
            CAPTURE(r.inputs);
            CAPTURE(r.theta_i);
            CAPTURE(r.theta_r);
            CAPTURE(r.phi);
            CAPTURE(r.sigma);
            CAPTURE(r.rho);
            const auto at = [&](const char* m) {
                return eval(m, r.theta_i, r.theta_r, r.phi, r.sigma, r.rho);
            };
            REQUIRE(r.value.size() == 5);
            for (const auto& [model, value] : r.value) {
                CAPTURE(model);
                // The table is unclamped (its on-full-l1 at grazing back-scatter is negative);
                // evaluate() clamps the sum at 0.
                CHECK(at(model.c_str()) == doctest::Approx(std::max(value, 0.0)).epsilon(1e-12));
            }
        }
    }

    TEST_CASE("the table's negative L1 is clamped to 0, and the sum is clamped, not the terms")
    {
        // The row at grazing back-scatter (theta 89.9 deg, phi = pi), the table's one negative.
        const std::vector<test::ReferenceRow> rows = test::reference_values();
        const auto negative =
            std::find_if(rows.begin(), rows.end(),
                         [](const test::ReferenceRow& r) { return r.value.at("on-full-l1") < 0; });
        REQUIRE(negative != rows.end());
        const test::ReferenceRow& r = *negative;
        REQUIRE(r.value.at("on-full") > 0);
        CHECK(eval("on-full-l1", r.theta_i, r.theta_r, r.phi, r.sigma, r.rho) == 0.0);
        CHECK(eval("on-full", r.theta_i, r.theta_r, r.phi, r.sigma, r.rho) ==
              doctest::Approx(r.value.at("on-full")).epsilon(1e-9));
    }

    TEST_CASE("the vector form equals the paper's equations in angles over a dense grid")
    {
        double worst = 0;
        const double sigmas[] = {0, 0.05, 0.2, 0.5, 0.8, 1.0, 1.3, kPi / 2, 3.0};
        for (int i = 0; i <= 44; ++i)
            for (int j = 0; j <= 44; ++j)
                for (int p = 0; p <= 24; ++p)
                    for (double s : sigmas) {
                        // up to 88 degrees: the paper's tan(beta) form is exact there too
                        const double ti = i * 2.0 * kPi / 180, tr = j * 2.0 * kPi / 180;
                        const double phi = p * kPi / 12 - kPi; // [-pi, pi]
                        const double full = std::max(0.0, paper_l1(ti, tr, phi, s, 0.7) +
                                                              paper_l2(ti, tr, phi, s, 0.7));
                        const double l1 = std::max(0.0, paper_l1(ti, tr, phi, s, 0.7));
                        const double e1 = std::abs(eval("on-full", ti, tr, phi, s, 0.7) - full);
                        const double e2 = std::abs(eval("on-full-l1", ti, tr, phi, s, 0.7) - l1);
                        const double e3 = std::abs(eval("on-simple", ti, tr, phi, s, 0.7) -
                                                   paper_simple(ti, tr, phi, s, 0.7, 0.33));
                        const double e4 = std::abs(eval("on-simple-057", ti, tr, phi, s, 0.7) -
                                                   paper_simple(ti, tr, phi, s, 0.7, 0.57));
                        worst = std::max({worst, e1, e2, e3, e4});
                    }
        MESSAGE("worst |vector form - paper in angles| = " << worst << " (1/sr)");
        CHECK(worst < 1e-12);
    }

    TEST_CASE("sigma = 0 reproduces Lambert exactly, in double and in float")
    {
        for (const Model& m : all_models()) {
            CAPTURE(m.name());
            for (int i = 0; i <= 18; ++i)
                for (int j = 0; j <= 18; ++j)
                    for (int p = 0; p < 8; ++p) {
                        const double ti = i * 5.0 * kPi / 180, tr = j * 5.0 * kPi / 180;
                        const glm::dvec3 n(0, 0, 1), l = light_direction(ti),
                                                     v = view_direction(tr, p * kPi / 4);
                        const double lam = evaluate(parse_model("lambert"), n, l, v, 0.0, 0.6);
                        const float lam_f = evaluate(parse_model("lambert"), glm::vec3(n),
                                                     glm::vec3(l), glm::vec3(v), 0.0f, 0.6f);
                        if (m.is_chapter_port()) {
                            // The literal ports take acos(dot) and tan(beta): close, not exact.
                            CHECK(evaluate(m, n, l, v, 0.0, 0.6) ==
                                  doctest::Approx(lam).epsilon(1e-12));
                            continue;
                        }
                        CHECK(evaluate(m, n, l, v, 0.0, 0.6) == lam);
                        CHECK(evaluate(m, glm::vec3(n), glm::vec3(l), glm::vec3(v), 0.0f, 0.6f) ==
                              lam_f);
                    }
        }
    }

    TEST_CASE("reciprocity: f_r = Lr/(E0 cos theta_i) is unchanged by swapping the directions")
    {
        for (const Model& m : all_models()) {
            CAPTURE(m.name());
            double worst = 0;
            for (int i = 1; i <= 17; ++i)
                for (int j = 1; j <= 17; ++j)
                    for (int p = 0; p <= 8; ++p)
                        for (double s : {0.2, 0.6, 1.2}) {
                            const double ti = i * 5.0 * kPi / 180, tr = j * 5.0 * kPi / 180;
                            const double phi = p * kPi / 8;
                            const double f1 =
                                eval(m.name().c_str(), ti, tr, phi, s, 0.9) / std::cos(ti);
                            const double f2 =
                                eval(m.name().c_str(), tr, ti, phi, s, 0.9) / std::cos(tr);
                            worst = std::max(worst, std::abs(f1 - f2));
                        }
            CHECK(worst < 1e-12);
        }
    }

    TEST_CASE("model names round-trip and bad names are refused")
    {
        for (const Model& m : all_models())
            CHECK(parse_model(m.name()) == m);
        CHECK(all_models().size() == 15);
        CHECK(parse_model("on-full+lut").uses_full_lut());
        CHECK(!parse_model("on-simple+lut").uses_full_lut());
        CHECK(!parse_model("on-full+lut").uses_onlab_lut());
        CHECK_THROWS_WITH_AS(parse_model("on-ful"), doctest::Contains("unknown model 'on-ful'"),
                             std::runtime_error);
    }

    TEST_CASE("a user model has no C++ reference: both evaluate()s name it and the GL backend")
    {
        const Model user = parse_model("file:shaders/my model.glsl");
        const std::string expected =
            "model 'file:shaders/my model.glsl' has no C++ reference: use --backend gl";
        CHECK(test::usage_error([&] {
                  evaluate(user, glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1), 0.3,
                           0.8);
              }) == expected);
        CHECK(test::usage_error([&] {
                  evaluate(user, glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), 0.3f,
                           0.8f);
              }) == expected);
        CHECK(test::usage_error([&] {
                  require_builtin({Model{ModelId::lambert}, user});
              }) == expected);
        require_builtin(all_models()); // every built-in model has one: no throw
    }
}
