// The C++ double reference against numbers it cannot share a misreading with: values computed
// independently from the paper's equations, and the paper's equations transcribed here in
// spherical coordinates (the reference itself is written in vectors).
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "brdf/models.h"
#include "brdf/oren_nayar.h"
#include "usage_error.h"

using namespace onlab;

namespace {

// Copied from tests/data/oren_nayar_values.csv: Lr/E0 (1/sr) computed independently from
// the equations of Oren & Nayar, SIGGRAPH 1994, cross-checked against two public implementations'
// formulas to 5e-14. Unclamped: the on-full-l1 value of the 12th row is negative.
struct ReferenceRow {
    double theta_i, theta_r, phi, sigma, rho;
    double lambert, on_full, on_full_l1, on_simple, on_simple_057;
};
const ReferenceRow kReference[] = {
    {0, 0, 0, 0.29999999999999999, 1, 0.31830988618379069, 0.30634226124220532, 0.28420525552124171,
     0.28420525552124171, 0.29660693939853222},
    {0.52359877559829882, 1.0471975511965976, 0, 0.5, 1, 0.27566444771089604, 0.28926549442602473,
     0.26186025693429821, 0.26186025693429821, 0.27924867878317722},
    {1.0471975511965976, 0.52359877559829882, 3.1415926535897931, 0.5, 1, 0.15915494309189537,
     0.11942763459269061, 0.099649608038873197, 0.12485430880484896, 0.13489351884008205},
    {0.78539816339744828, 0.78539816339744828, 1.5707963267948966, 1, 1, 0.22507907903927654,
     0.17593757709239111, 0.14207612272365039, 0.14046288391172898, 0.1533978436764496},
    {1.3089969389957472, 1.3089969389957472, 0, 1, 1, 0.082384660788780761, 0.17780946680557444,
     0.17402236465033796, 0.17402236465033796, 0.17875688852115529},
    {1.2217304763960306, 0.3490658503988659, 3.1415926535897931, 1, 1, 0.10886839289455742,
     0.069934865799911691, 0.052747623613455287, 0.067940425640964405, 0.07419693018928436},
    {1.0471975511965976, 0, 0, 0.5, 1, 0.15915494309189537, 0.14265453270328463,
     0.12485430880484896, 0.12485430880484896, 0.13489351884008205},
    {0, 1.3962634015954636, 0, 1, 1, 0.31830988618379069, 0.24653184344795556, 0.19864451543800474,
     0.19864451543800474, 0.21693731096602295},
    {0.69813170079773179, 0.87266462599716477, 0, 0, 1, 0.24383951950092722, 0.24383951950092722,
     0.24383951950092722, 0.24383951950092722, 0.24383951950092722},
    {1.0471975511965976, 1.0471975511965976, 0, 1.5707963267948966, 1, 0.15915494309189537,
     0.2068928684906087, 0.19261388531739346, 0.19261388531739346, 0.19815994124087694},
    {1.5533430342749532, 1.5533430342749532, 0, 0.5, 1, 0.0055552735066849981, 0.10966279065056221,
     0.10964906038961286, 0.10964906038961286, 0.10999947713730115},
    {1.5690509975429023, 1.5690509975429023, 3.1415926535897931, 1, 1, 0.00055555527350241701,
     7.6318726073566203e-05, -9.0653869636332673e-05, 0.00034669990752406475,
     0.0003786268424506918},
    {0.52359877559829882, 1.0471975511965976, 0, 0.5, 0.5, 0.13783222385544802, 0.13778143784008073,
     0.1309301284671491, 0.1309301284671491, 0.13962433939158861},
    {1.0471975511965976, 0.52359877559829882, 3.1415926535897931, 0.5, 0.25, 0.039788735772973843,
     0.026148528669331886, 0.024912402009718299, 0.031213577201212241, 0.033723379710020512},
    {0.3490658503988659, 1.2217304763960306, 0.78539816339744828, 0.69999999999999996,
     0.80000000000000004, 0.23929076093608839, 0.21483928438585925, 0.19001749643573629,
     0.18979639101981444, 0.20598403108313934},
    {0.87266462599716477, 0.17453292519943295, 2.3561944901923448, 0.20000000000000001,
     0.59999999999999998, 0.12276339052780391, 0.11748201008800715, 0.11450996817432545,
     0.11612753158035505, 0.11873836133017099},
};

double eval(const char* model, double ti, double tr, double phi, double sigma, double rho)
{
    return evaluate(parse_model(model), {0, 0, 1}, light_direction(ti), view_direction(tr, phi),
                    sigma, rho);
}

// ---- The paper, transcribed in its own variables (independent of the vector form) ----------
const double pi = M_PI;

double paper_l1(double ti, double tr, double phi, double s, double rho)
{
    const double a = std::max(ti, tr), b = std::min(ti, tr), s2 = s * s;
    const double c1 = 1 - 0.5 * s2 / (s2 + 0.33);
    const double c2 = std::cos(phi) >= 0
                          ? 0.45 * s2 / (s2 + 0.09) * std::sin(a)
                          : 0.45 * s2 / (s2 + 0.09) * (std::sin(a) - std::pow(2 * b / pi, 3));
    const double c3 = 0.125 * s2 / (s2 + 0.09) * std::pow(4 * a * b / (pi * pi), 2);
    return rho / pi * std::cos(ti) *
           (c1 + std::cos(phi) * c2 * std::tan(b) +
            (1 - std::abs(std::cos(phi))) * c3 * std::tan((a + b) / 2));
}

double paper_l2(double ti, double tr, double phi, double s, double rho)
{
    const double b = std::min(ti, tr), s2 = s * s;
    return 0.17 * rho * rho / pi * std::cos(ti) * s2 / (s2 + 0.13) *
           (1 - std::cos(phi) * std::pow(2 * b / pi, 2));
}

double paper_simple(double ti, double tr, double phi, double s, double rho, double k)
{
    const double a = std::max(ti, tr), b = std::min(ti, tr), s2 = s * s;
    const double A = 1 - 0.5 * s2 / (s2 + k), B = 0.45 * s2 / (s2 + 0.09);
    return rho / pi * std::cos(ti) *
           (A + B * std::max(0.0, std::cos(phi)) * std::sin(a) * std::tan(b));
}

} // namespace

TEST_SUITE("reference")
{
    TEST_CASE("the reference reproduces the independent values")
    {
        for (const ReferenceRow& r : kReference) {
            CAPTURE(r.theta_i);
            CAPTURE(r.theta_r);
            CAPTURE(r.phi);
            CAPTURE(r.sigma);
            CAPTURE(r.rho);
            const auto at = [&](const char* m) {
                return eval(m, r.theta_i, r.theta_r, r.phi, r.sigma, r.rho);
            };
            CHECK(at("lambert") == doctest::Approx(r.lambert).epsilon(1e-12));
            CHECK(at("on-full") == doctest::Approx(std::max(r.on_full, 0.0)).epsilon(1e-12));
            CHECK(at("on-full-l1") == doctest::Approx(std::max(r.on_full_l1, 0.0)).epsilon(1e-12));
            CHECK(at("on-simple") == doctest::Approx(r.on_simple).epsilon(1e-12));
            CHECK(at("on-simple-057") == doctest::Approx(r.on_simple_057).epsilon(1e-12));
        }
    }

    TEST_CASE("the table's negative L1 is clamped to 0, and the sum is clamped, not the terms")
    {
        const ReferenceRow& r = kReference[11];
        REQUIRE(r.on_full_l1 < 0);
        REQUIRE(r.on_full > 0);
        CHECK(eval("on-full-l1", r.theta_i, r.theta_r, r.phi, r.sigma, r.rho) == 0.0);
        CHECK(eval("on-full", r.theta_i, r.theta_r, r.phi, r.sigma, r.rho) ==
              doctest::Approx(r.on_full).epsilon(1e-9));
    }

    TEST_CASE("the vector form equals the paper's equations in angles over a dense grid")
    {
        double worst = 0;
        const double sigmas[] = {0, 0.05, 0.2, 0.5, 0.8, 1.0, 1.3, pi / 2, 3.0};
        for (int i = 0; i <= 44; ++i)
            for (int j = 0; j <= 44; ++j)
                for (int p = 0; p <= 24; ++p)
                    for (double s : sigmas) {
                        // up to 88 degrees: the paper's tan(beta) form is exact there too
                        const double ti = i * 2.0 * pi / 180, tr = j * 2.0 * pi / 180;
                        const double phi = p * pi / 12 - pi; // [-pi, pi]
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
                        const double ti = i * 5.0 * pi / 180, tr = j * 5.0 * pi / 180;
                        const glm::dvec3 n(0, 0, 1), l = light_direction(ti),
                                                     v = view_direction(tr, p * pi / 4);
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
                            const double ti = i * 5.0 * pi / 180, tr = j * 5.0 * pi / 180;
                            const double phi = p * pi / 8;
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
