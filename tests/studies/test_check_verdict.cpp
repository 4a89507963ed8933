// onlab check's verdict: judged over onlab's own domain (sigma in [0, 1e6]), the probes beyond it
// reported apart and counted only when asked; a failing verdict names its first reason (the first
// NaN, the first Inf, the most negative value, or the largest error) and the point, the shader's
// numbers as they are. C++ stand-ins (check_stand_ins.h): no GL.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "brdf/extreme_regions.h"
#include "check_stand_ins.h"
#include "studies/check.h"

using namespace onlab;
using namespace onlab::test;

namespace {

// Eq. 47 as a textbook writes it, sigma^2 in float and unclamped: at sigma = 1e20 (beyond onlab's
// domain) it overflows to inf, and A = 1 - 0.5 inf/inf is NaN wherever the light is up.
double textbook_on(const EvalPoint& p) { return simple_on(p, true, true); }

ShaderBatch batch_of(double (*f)(const EvalPoint&))
{
    return [f](const std::vector<EvalPoint>& points) {
        std::vector<double> v;
        for (const EvalPoint& p : points)
            v.push_back(f(p));
        return v;
    };
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

TEST_SUITE("check")
{
    TEST_CASE("check: the stability study's regions keep sigma = 1e20, marked beyond the domain")
    {
        size_t beyond = 0;
        for (const Region& region : extreme_regions())
            for (const Probe& p : region.probes) {
                CAPTURE(region.name);
                CAPTURE(p.sigma);
                CHECK(beyond_domain(p) == (p.sigma > 1e6)); // kMaxSigma, render's and eval's
                if (beyond_domain(p)) {
                    CHECK(region.name == "sigma extremes");
                    CHECK(p.sigma == 1e20);
                    ++beyond;
                }
            }
        CHECK(beyond == 19 * 19 * 5); // theta_i, theta_r over the coarse thetas, five phi
    }

    TEST_CASE("check: NaN at sigma = 1e20 alone is reported apart and fails only when counted")
    {
        const CheckReport r = measure_check(batch_of(textbook_on), "textbook");
        // sigma^2 in float: within ~1e-7 of on-simple in the domain (the regions' few ULP aside).
        CHECK(row(r, ModelId::on_simple).max < 1e-6);
        CHECK(row(r, ModelId::on_simple).region_max < 2e-6);
        CHECK(r.faults.total() == 0);
        CHECK(r.beyond_probes == 19 * 19 * 5);
        CHECK(r.beyond_faults.nan == r.beyond_probes); // every one lit: theta_i <= 89.9 deg
        CHECK(region(r, "sigma extremes").faults.total() == 0);
        CHECK(region(r, "sigma extremes").beyond_faults.nan == r.beyond_probes);
        // Within onlab's domain it is on-simple: the verdict passes.
        CHECK(check_passes(r, {ModelId::on_simple}, 1e-3));
        const CheckVerdict pass = check_verdict(r, {ModelId::on_simple}, 1e-3);
        CHECK(pass.reason.empty());
        CHECK(pass.kind.empty());

        // Counted, the first NaN beyond the domain is the reason: sigma extremes' first probe
        // at 1e20 (theta_i, theta_r, phi all 0, rho 0.8).
        const CheckVerdict v = check_verdict(r, {ModelId::on_simple}, 1e-3, true);
        CHECK_FALSE(v.pass);
        CHECK(v.beyond_domain);
        CHECK(v.kind == "nan");
        REQUIRE(v.at);
        CHECK(v.at->sigma == 1e20);
        CHECK(v.at->beyond_domain);
        CHECK(v.at->where == "the region \"sigma extremes\"");
        CHECK(v.reason ==
              "NaN at theta_i = 0 deg, theta_r = 0 deg, phi = 0 deg, sigma = 1e20 rad, rho = 0.8, "
              "in the region \"sigma extremes\", beyond onlab's domain (sigma <= 1e6); 1805 NaN in "
              "all, this the first");

        // The report keeps them apart: their own table and counts, in the Markdown and the JSON.
        const std::string md = check_markdown(r, Model{ModelId::on_simple}, v);
        CHECK(contains(md, "(grid, extreme regions and white furnace, sigma <= 1e6); beyond that "
                           "domain, NaN 1805, Inf 0, negative 0 over 1805 probes"));
        CHECK(contains(md, "\n| sigma extremes | 1805 | 1805 | 0 | 0 | 0 | 0 |\n"));
        CHECK(contains(md, "- verdict against on-simple: fail: " + v.reason + "\n"));
        const std::string json = check_json(r, Model{ModelId::on_simple}, v);
        CHECK(contains(json, "\"verdict_reason\": \"NaN at theta_i = 0 deg,"));
        CHECK(contains(json, "\"beyond_domain_counted\": true"));
        CHECK(contains(json, "\"value_text\": \"NaN\""));
    }

    TEST_CASE("check: a NaN at the normal fails the verdict naming the grid's first such point")
    {
        const ShaderBatch base = stand_in(ModelId::on_simple, 1, same);
        const ShaderBatch nan_at_normal = [&](const std::vector<EvalPoint>& points) {
            std::vector<double> v = base(points);
            for (size_t k = 0; k < points.size(); ++k)
                if (points[k].l.z >= 1) // the light along the normal (or a few ULP past it)
                    v[k] = NAN;
            return v;
        };
        const CheckReport r = measure_check(nan_at_normal, "x");
        // Even against a tolerance nothing else could exceed.
        const CheckVerdict v = check_verdict(r, {ModelId::on_simple}, 1e9);
        CHECK_FALSE(v.pass);
        CHECK(v.kind == "nan");
        // The dense grid is checked first; its first point is theta_i = theta_r = phi = sigma = 0,
        // rho = 1.
        CHECK(v.reason.rfind("NaN at theta_i = 0 deg, theta_r = 0 deg, phi = 0 deg, sigma = 0 "
                             "rad, rho = 1, in the dense grid; ",
                             0) == 0);
        CHECK(v.reason.find(std::to_string(r.faults.nan) + " NaN in all, this the first") !=
              std::string::npos);
        CHECK(r.faults.nan_at->where == "the dense grid");
    }

    TEST_CASE("check: a shader off by a scale fails naming its largest error and the point")
    {
        // Twice on-simple: pi |2u - u| / rho = pi u / rho, 1 facing the light at sigma = 0 (more
        // by a few ULP where the region hands the shader a light a few ULP longer than 1).
        const CheckReport r = measure_check(stand_in(ModelId::on_simple, 2, same), "x");
        CHECK(r.faults.total() == 0);
        const CheckVerdict v = check_verdict(r, {ModelId::on_simple}, 1e-3);
        CHECK_FALSE(v.pass);
        CHECK(v.kind == "error");
        CHECK(v.error == doctest::Approx(1).epsilon(1e-5));
        REQUIRE(v.at);
        CHECK(v.at->theta_i_deg < 0.01);
        CHECK(v.at->sigma <= 1e-8);
        CHECK(v.at->value == doctest::Approx(2 * v.at->reference).epsilon(1e-5));
        CHECK(v.reason == "largest error " + exact_number(v.error) + " (pi Lr/(rho E0)) at " +
                              describe(*v.at) + ": the shader's value " +
                              exact_number(v.at->value) + ", on-simple's " +
                              exact_number(v.at->reference));
        // The error's figure is the verdict's bound: the same error within it passes.
        CHECK(check_passes(r, {ModelId::on_simple}, v.error));
        CHECK_FALSE(check_passes(r, {ModelId::on_simple}, std::nextafter(v.error, 0.0)));
    }

    TEST_CASE("check: numbers in a reason as they are")
    {
        CHECK(exact_number(NAN) == "NaN");
        CHECK(exact_number(INFINITY) == "Inf");
        CHECK(exact_number(-INFINITY) == "-Inf");
        CHECK(exact_number(1e20) == "1e20");
        CHECK(exact_number(1e-7) == "1e-7");
        CHECK(exact_number(0.1) == "0.1");
        CHECK(exact_number(double(0.1f)) == "0.10000000149011612"); // a float's value, whole
        CHECK(exact_number(-0.25) == "-0.25");
        CHECK(exact_number(2.1415927054031716) == "2.1415927054031716");
    }
    TEST_CASE("check: a negative value fails naming the lowest, a NaN before any negative")
    {
        const ShaderBatch base = stand_in(ModelId::on_simple, 1, same);
        const auto broken = [&](bool with_nan) {
            return [=](const std::vector<EvalPoint>& points) {
                std::vector<double> v = base(points);
                for (size_t k = 0; k < points.size(); ++k) {
                    const EvalPoint& p = points[k];
                    if (p.v.z < 0.5 && p.v.z > 0)
                        v[k] = -0.25;
                    if (p.l.z >= 1 && p.v.z >= 1 && p.sigma == 0)
                        v[k] = -0.5; // the lowest, first at the grid's first point
                    if (with_nan && p.sigma == 1.0 && p.l.z < 0.5 && p.l.z > 0)
                        v[k] = NAN;
                }
                return v;
            };
        };
        const CheckReport r = measure_check(broken(false), "x");
        const CheckVerdict v = check_verdict(r, {ModelId::on_simple}, 1e9);
        CHECK(v.kind == "negative");
        CHECK(v.reason.rfind("a negative value, -0.5, at theta_i = 0 deg, theta_r = 0 deg, phi = 0 "
                             "deg, sigma = 0 rad, rho = 1, in the dense grid; " +
                                 std::to_string(r.faults.negative) +
                                 " negative in all, this the lowest",
                             0) == 0);
        const CheckReport n = measure_check(broken(true), "x");
        const CheckVerdict w = check_verdict(n, {ModelId::on_simple}, 1e9);
        CHECK(w.kind == "nan");
        REQUIRE(w.at);
        CHECK(w.at->sigma == 1.0);
        CHECK(w.reason.rfind("NaN at ", 0) == 0);
    }
}
