// Fujii's and the EON models against independent transcriptions, the albedo integrator against
// integrals with closed forms, and the energy each model reflects (onlab albedo).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "base/numbers.h"
#include "brdf/albedo.h"
#include "brdf/eon.h"
#include "brdf/models.h"
#include "support.h"

using namespace onlab;

namespace {

// The EON listing of Portsmouth, Kutz and Hill 2025 (JCGT 14(1), listing 1), transcribed with its
// own guards (max(1e-7, ...)) and its own E_FON with the (Si/mu)(1 - Si^3) form: a second
// reading of the paper that onlab's deficit form must agree with away from those guards.
namespace listing {
const double constant1_FON = 0.5 - 2.0 / (3.0 * kPi);
const double constant2_FON = 2.0 / 3.0 - 28.0 / (15.0 * kPi);

double E_FON_exact(double mu, double r)
{
    double AF = 1.0 / (1.0 + constant1_FON * r);
    double BF = r * AF;
    double Si = std::sqrt(1.0 - mu * mu);
    double G =
        Si * (std::acos(mu) - Si * mu) + (2.0 / 3.0) * ((Si / mu) * (1.0 - Si * Si * Si) - Si);
    return AF + (BF / kPi) * G;
}

double E_FON_approx(double mu, double r)
{
    double mucomp = 1.0 - mu;
    const double g1 = 0.0571085289, g2 = 0.491881867, g3 = -0.332181442, g4 = 0.0714429953;
    double GoverPi = mucomp * (g1 + mucomp * (g2 + mucomp * (g3 + mucomp * g4)));
    return (1.0 + r * GoverPi) / (1.0 + constant1_FON * r);
}

// f_r (no cosine), directions in the local frame, z the normal.
double f_EON(double rho, double r, glm::dvec3 wi, glm::dvec3 wo, bool exact)
{
    double mu_i = wi.z, mu_o = wo.z;
    double s = glm::dot(wi, wo) - mu_i * mu_o;
    double sovertF = s > 0.0 ? s / std::max(mu_i, mu_o) : s;
    double AF = 1.0 / (1.0 + constant1_FON * r);
    double f_ss = (rho / kPi) * AF * (1.0 + r * sovertF);
    double EFo = exact ? E_FON_exact(mu_o, r) : E_FON_approx(mu_o, r);
    double EFi = exact ? E_FON_exact(mu_i, r) : E_FON_approx(mu_i, r);
    double avgEF = AF * (1.0 + constant2_FON * r);
    double rho_ms = (rho * rho) * avgEF / (1.0 - rho * (1.0 - avgEF));
    const double eps = 1.0e-7;
    double f_ms = (rho_ms / kPi) * std::max(eps, 1.0 - EFo) * std::max(eps, 1.0 - EFi) /
                  std::max(eps, 1.0 - avgEF);
    return f_ss + f_ms;
}
} // namespace listing

// Fujii 2013 in angles: Lr/E0 = rho cos(theta_i) (A + B s/t), A = 1/(pi + (pi/2 - 2/3) r), B = r A.
double fujii_in_angles(double ti, double tr, double phi, double r, double rho)
{
    const double s = std::sin(ti) * std::sin(tr) * std::cos(phi);
    const double t = s > 0 ? std::max(std::cos(ti), std::cos(tr)) : 1.0;
    const double a = 1 / (kPi + (kPi / 2 - 2.0 / 3.0) * r), b = r * a;
    return rho * std::cos(ti) * (a + b * s / t);
}

} // namespace

TEST_SUITE("energy")
{
    TEST_CASE("fujii is Fujii's formula, in angles")
    {
        double worst = 0;
        for (int i = 0; i < 18; ++i)
            for (int j = 0; j <= 18; ++j)
                for (int p = 0; p <= 8; ++p)
                    for (double r : {0.0, 0.3, 0.7, 1.0}) {
                        const double ti = i * 5 * kPi / 180, tr = j * 5 * kPi / 180,
                                     phi = p * kPi / 8;
                        const double ours =
                            brdf::fujii(glm::dvec3(0, 0, 1), light_direction(ti),
                                        view_direction(tr, phi), brdf::fon_roughness(r), 0.8);
                        worst =
                            std::max(worst, std::abs(ours - fujii_in_angles(ti, tr, phi, r, 0.8)));
                    }
        CHECK(worst < 1e-14);
    }

    TEST_CASE("the sigma -> r mapping gives fujii the lobe shape of on-simple where s > 0")
    {
        // r = B/A of eq. 47, so fujii / A_F and on-simple / A are the same function for s >= 0.
        for (double sigma : {0.1, 0.4, 1.0, 3.0, 100.0}) {
            const brdf::Roughness<double> r = brdf::on_roughness(sigma);
            const double a_qon = 1 - 0.5 * r.r33;
            CHECK(r.fon_r >= 0);
            CHECK(r.fon_r < 0.9);
            for (double tr : {0.0, 0.3, 0.9, 1.4})
                for (double phi : {0.0, 0.5, 1.2}) {
                    const glm::dvec3 n(0, 0, 1), l = light_direction(0.7),
                                                 v = view_direction(tr, phi);
                    CHECK(brdf::fujii(n, l, v, r, 1.0) / r.fon_a ==
                          doctest::Approx(brdf::on_simple(n, l, v, r, 1.0, false) / a_qon)
                              .epsilon(1e-13));
                }
        }
        CHECK(brdf::on_roughness(0.0).fon_r == 0);
        CHECK(brdf::on_roughness(1e6).fon_r == doctest::Approx(0.9).epsilon(1e-9));
    }

    TEST_CASE("eon and eon-approx are the published listing, away from its guards")
    {
        double worst_exact = 0, worst_approx = 0;
        for (int i = 0; i < 18; ++i)
            for (int j = 0; j < 18; ++j)
                for (int p = 0; p <= 8; ++p)
                    for (double r : {0.05, 0.3, 0.7, 1.0})
                        for (double rho : {0.2, 1.0}) {
                            const double ti = (2 + i * 5) * kPi / 180, tr = (2 + j * 5) * kPi / 180;
                            const glm::dvec3 l = light_direction(ti),
                                             v = view_direction(tr, p * kPi / 8);
                            const brdf::Roughness<double> rr = brdf::fon_roughness(r);
                            const glm::dvec3 n(0, 0, 1);
                            const double e = brdf::eon(n, l, v, rr, rho, true);
                            const double ea = brdf::eon(n, l, v, rr, rho, false);
                            const double cos_i = std::cos(ti);
                            worst_exact =
                                std::max(worst_exact,
                                         std::abs(e - listing::f_EON(rho, r, l, v, true) * cos_i));
                            worst_approx = std::max(
                                worst_approx,
                                std::abs(ea - listing::f_EON(rho, r, l, v, false) * cos_i));
                        }
        MESSAGE("eon vs listing " << worst_exact << ", eon-approx vs listing " << worst_approx);
        CHECK(worst_exact < 1e-12);
        CHECK(worst_approx < 1e-12);
    }

    TEST_CASE("the guarded edge cases: mu = 0 (inf * 0 in the listing) and mu above 1")
    {
        CHECK(std::isnan(listing::E_FON_exact(0.0, 0.5))); // the listing's own form at mu = 0
        const brdf::Roughness<double> r = brdf::fon_roughness(0.5);
        CHECK(brdf::fon_albedo(0.0, r, true) ==
              doctest::Approx(1.0).epsilon(1e-15)); // E_FON(0) = 1
        CHECK(brdf::fon_albedo(1e-300, r, true) == doctest::Approx(1.0).epsilon(1e-15));
        CHECK(brdf::fon_albedo(1.0 + 1e-7, r, true) == brdf::fon_albedo(1.0, r, true));
        CHECK(std::isfinite(brdf::fon_albedo(1.0f + 1e-6f, brdf::fon_roughness(1.0f), true)));
        // grazing light and view in float, where t -> 0
        const glm::vec3 n(0, 0, 1), l(1, 0, 1e-30f), v(1, 0, 1e-30f);
        for (bool exact : {true, false}) {
            const float f = brdf::eon(n, glm::normalize(l), glm::normalize(v),
                                      brdf::fon_roughness(1.0f), 1.0f, exact);
            CHECK(std::isfinite(f));
            CHECK(f >= 0);
        }
    }

    TEST_CASE("Gauss-Legendre integrates polynomials of degree 2n - 1 exactly")
    {
        for (int n : {1, 2, 5, 24, 48}) {
            const GaussLegendre g = gauss_legendre(n);
            for (int k = 0; k <= 2 * n - 1; ++k) {
                double sum = 0;
                for (int i = 0; i < n; ++i)
                    sum += g.w[i] * std::pow(g.x[i], k);
                CAPTURE(n);
                CAPTURE(k);
                CHECK(sum == doctest::Approx(k % 2 ? 0.0 : 2.0 / (k + 1)).epsilon(1e-13).scale(1));
            }
        }
    }

    TEST_CASE("the albedo integrator on integrands with closed forms")
    {
        for (double ti : {0.0, 0.4, 1.0, 1.5}) {
            CAPTURE(ti);
            // Lambert: E = rho
            const Albedo lam = directional_albedo(parse_model("lambert"), ti, 0.0, 0.7);
            CHECK(lam.value == doctest::Approx(0.7).epsilon(1e-13));
            CHECK(lam.error < 1e-12);
            // Lr/E0 = cos_i cos_r: E = 2 pi / 3
            const Albedo c = directional_albedo(
                [](const glm::dvec3& l, const glm::dvec3& v) { return l.z * v.z; }, ti);
            CHECK(c.value == doctest::Approx(2 * kPi / 3).epsilon(1e-13));
            // Lr/E0 = cos_i max(0, s), a kink at phi = pi/2: E = 2 sin(theta_i) / 3
            const Albedo k = directional_albedo(
                [](const glm::dvec3& l, const glm::dvec3& v) {
                    return l.z * std::max(0.0, glm::dot(l, v) - l.z * v.z);
                },
                ti);
            CHECK(k.value == doctest::Approx(2 * std::sin(ti) / 3).epsilon(1e-12).scale(1));
            // FON: the published closed form of its albedo, E = A + (B/pi) G(mu)
            for (double r : {0.2, 1.0}) {
                const Albedo f = directional_albedo(
                    [r](const glm::dvec3& l, const glm::dvec3& v) {
                        return brdf::fujii(glm::dvec3(0, 0, 1), l, v, brdf::fon_roughness(r), 1.0);
                    },
                    ti);
                CHECK(f.value ==
                      doctest::Approx(listing::E_FON_exact(std::cos(ti), r)).epsilon(1e-11));
            }
        }
        CHECK_THROWS(directional_albedo(parse_model("lambert"), kPi / 2, 0.0, 1.0));
    }

    TEST_CASE("the albedo integrator evaluates 20 n^2 points, half of them at theta_i = 0")
    {
        // 2 x 2 pieces, each with the n-point and the 2n-point rule: 4 (n^2 + 4 n^2); at
        // theta_i = 0 theta_r has one piece (docs/albedo-quadrature.md).
        for (int n : {3, 24}) {
            CAPTURE(n);
            long calls = 0;
            const Radiance count = [&](const glm::dvec3&, const glm::dvec3&) {
                ++calls;
                return 0.1;
            };
            directional_albedo(count, 0.5, n);
            CHECK(calls == 20L * n * n);
            calls = 0;
            directional_albedo(count, 0.0, n);
            CHECK(calls == 10L * n * n);
        }
    }

    TEST_CASE("eon keeps the white furnace within 1e-3 at every theta_i and r, and fujii does not")
    {
        double worst_eon = 0, worst_approx = 0, worst_fujii = 0;
        for (int i = 0; i <= 18; ++i) {
            const double ti = std::min(i * 5.0, 89.9) * kPi / 180;
            for (int k = 0; k <= 10; ++k) {
                const brdf::Roughness<double> r = brdf::fon_roughness(k / 10.0);
                const auto albedo = [&](auto model) {
                    return directional_albedo(
                               [&](const glm::dvec3& l, const glm::dvec3& v) {
                                   return model(glm::dvec3(0, 0, 1), l, v);
                               },
                               ti, 16)
                        .value;
                };
                using V = const glm::dvec3&;
                worst_eon =
                    std::max(worst_eon, std::abs(1 - albedo([&](V n, V l, V v) {
                                                     return brdf::eon(n, l, v, r, 1.0, true);
                                                 })));
                worst_approx =
                    std::max(worst_approx, std::abs(1 - albedo([&](V n, V l, V v) {
                                                        return brdf::eon(n, l, v, r, 1.0, false);
                                                    })));
                worst_fujii =
                    std::max(worst_fujii, std::abs(1 - albedo([&](V n, V l, V v) {
                                                       return brdf::fujii(n, l, v, r, 1.0);
                                                   })));
            }
        }
        MESSAGE("white furnace, worst |1 - E|: eon " << worst_eon << ", eon-approx " << worst_approx
                                                     << ", fujii " << worst_fujii);
        CHECK(worst_eon < 1e-3);
        CHECK(worst_approx < 1e-3);
        CHECK(worst_fujii > 0.1); // FON loses energy: the reason EON exists
    }

    TEST_CASE("onlab albedo: CSV, the furnace table, bad input")
    {
        test::TempDir dir("albedo");
        const test::RunResult r =
            test::run_onlab({"albedo", "--models", "lambert,eon", "--sigmas", "0,1", "--rho", "0.5",
                             "--angles", "0,1.2", "--markdown", (dir / "furnace.md").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const std::vector<std::string> lines = test::lines_of(r.out);
        REQUIRE(lines.size() == 1 + 2 * 2 * 2);
        CHECK(lines[0] == "model,sigma,rho,theta_i,albedo");
        CHECK(lines[1] == "lambert,0,0.5,0,0.5");
        CHECK(lines[8].rfind("eon,1,0.5,1.2,", 0) == 0);
        const std::string md = test::read_file(dir / "furnace.md");
        CHECK(md.find("| eon | 1 | 1.000000 | 1.000000 |") != std::string::npos); // at rho = 1
        for (const std::vector<std::string>& bad :
             {std::vector<std::string>{"albedo", "--angles", "1.5708"},
              {"albedo", "--angles", "-0.1"},
              {"albedo", "--rho", "2"},
              {"albedo", "--sigmas", "nan"},
              {"albedo", "--models", "eon-exact"}}) {
            const test::RunResult b = test::run_onlab(bad);
            CHECK(b.exit_code == 2);
            CHECK(test::lines_of(b.err).size() == 1);
            CHECK(b.out.empty());
        }
    }
}
