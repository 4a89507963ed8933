// `onlab check --against MODEL` through the real GL: the verdict judged over onlab's own domain
// (sigma in [0, 1e6]), --beyond-domain counting the probes past it, and a failing verdict's one
// stderr line and JSON naming why: the first NaN or the largest error, and where. The tolerances
// and points expected come from the shaders themselves (each one's comment), not from a run.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/numbers.h"
#include "check_support.h"
#include "support.h"

using namespace onlab;
using json = nlohmann::json;
using test::check;
using test::Checked;
using test::region;

namespace {

const std::string kTextbook =
    (test::source_dir() / "tests/data/user/domain/on_simple_textbook.glsl").string();

// The failing verdict's stderr: one line, the reason the JSON gives after the line's head.
void check_fail_line(const Checked& c, const std::string& head)
{
    CHECK(c.run.exit_code == 1);
    REQUIRE(test::lines_of(c.run.err).size() == 1);
    CHECK(c.report["verdict"] == "fail");
    REQUIRE(c.report["verdict_reason"].is_string());
    CHECK(c.run.err == head + ": " + c.report["verdict_reason"].get<std::string>() + "\n");
}

} // namespace

TEST_SUITE("check")
{
    TEST_CASE("check: a textbook eq. 47, NaN only at sigma = 1e20, passes against on-simple")
    {
        const Checked c = check(kTextbook, {"--against", "on-simple"});
        CHECK(c.run.exit_code == 0);
        CHECK(c.run.err.empty());
        CHECK(c.report["verdict"] == "pass");
        CHECK(c.report["verdict_reason"].is_null());
        CHECK(c.report["beyond_domain_counted"] == false);
        // Within the domain: float rounding off on-simple, nothing broken.
        for (const json& a : c.report["against"])
            if (a["model"] == "on-simple")
                CHECK(a["max"].get<double>() < 1e-6);
        CHECK(c.report["nan"] == 0);
        CHECK(region(c.report, "sigma extremes")["nan"] == 0);
        // Beyond it, reported apart: every probe at sigma = 1e20 NaN (every one lit).
        const json& beyond = region(c.report, "sigma extremes")["beyond_domain"];
        CHECK(beyond["probes"] == 19 * 19 * 5);
        CHECK(beyond["nan"] == beyond["probes"]);
        CHECK(c.report["beyond_domain"]["faults"]["nan"] == beyond["nan"]);
        CHECK(c.report["beyond_domain"]["faults"]["nan_at"]["sigma"].get<double>() == 1e20);
        CHECK(c.run.out.find("\nBeyond onlab's domain (sigma > 1e6") != std::string::npos);
        CHECK(c.run.out.find("\n| sigma extremes | 1805 | 1805 | 0 | 0 |") != std::string::npos);
    }

    TEST_CASE("check: --beyond-domain counts sigma = 1e20, and the failing line names it")
    {
        const Checked c = check(kTextbook, {"--against", "on-simple", "--beyond-domain"});
        check_fail_line(c, "onlab: check: file:" + kTextbook +
                               " fails against on-simple within 0.001");
        // sigma extremes' first probe at 1e20: theta_i = theta_r = phi = 0, rho 0.8.
        CHECK(c.report["verdict_reason"].get<std::string>().rfind(
                  "NaN at theta_i = 0 deg, theta_r = 0 deg, phi = 0 deg, sigma = 1e20 rad, rho = "
                  "0.8, in the region \"sigma extremes\", beyond onlab's domain (sigma <= 1e6); ",
                  0) == 0);
        const json& f = c.report["verdict_failure"];
        CHECK(f["kind"] == "nan");
        CHECK(f["at"]["sigma"].get<double>() == 1e20);
        CHECK(f["at"]["beyond_domain"] == true);
        CHECK(f["at"]["value_text"] == "NaN");
        CHECK(c.report["beyond_domain_counted"] == true);
    }

    TEST_CASE("check: a NaN at the normal fails naming the grid's first point there")
    {
        test::TempDir dir("check-nan-normal");
        const std::string path = (dir / "nan_at_normal.glsl").string();
        // Lambert, but NaN where the light is along the normal (N.L >= 1).
        test::write_file(path, R"(#version 330 core
vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    float nl = dot(n, l);
    return nl >= 1.0 ? vec3(uintBitsToFloat(0x7fc00000u)) : rho * 0.3183098861837907 * max(nl, 0.0);
}
)");
        const Checked c = check(path, {"--against", "lambert"});
        check_fail_line(c, "onlab: check: file:" + path + " fails against lambert within 0.001");
        // The dense grid comes first, and its first point is the light along the normal.
        CHECK(c.report["verdict_reason"].get<std::string>().rfind(
                  "NaN at theta_i = 0 deg, theta_r = 0 deg, phi = 0 deg, sigma = 0 rad, rho = 1, "
                  "in the dense grid; ",
                  0) == 0);
        CHECK(c.report["verdict_failure"]["kind"] == "nan");
        CHECK(c.report["verdict_failure"]["at"]["where"] == "the dense grid");
    }

    TEST_CASE("check: a shader off by a scale fails naming its largest error and the point")
    {
        // no_inv_pi: pi times on-simple; facing the light at sigma ~ 0 the value is rho against
        // rho/pi: pi - 1 = 2.14159 off.
        const std::string path =
            (test::source_dir() / "tests/data/user/flawed/no_inv_pi.glsl").string();
        const Checked c = check(path, {"--against", "on-simple"});
        check_fail_line(c, "onlab: check: file:" + path + " fails against on-simple within 0.001");
        const json& f = c.report["verdict_failure"];
        CHECK(f["kind"] == "error");
        CHECK(f["largest_error"].get<double>() == doctest::Approx(kPi - 1).epsilon(1e-5));
        CHECK(f["at"]["theta_i_deg"].get<double>() < 0.01);
        CHECK(f["at"]["sigma"].get<double>() <= 1e-8);
        // The shader's float value, whole, against the model's.
        const std::string reason = c.report["verdict_reason"];
        CHECK(reason.rfind("largest error ", 0) == 0);
        CHECK(reason.find(": the shader's value " + f["at"]["value_text"].get<std::string>() +
                          ", on-simple's ") != std::string::npos);
        CHECK(f["at"]["value"].get<double>() ==
              doctest::Approx(kPi * f["at"]["reference"].get<double>()).epsilon(1e-5));
    }

    TEST_CASE("check: --beyond-domain without --against is refused, and --help describes it")
    {
        const Checked c = check(kTextbook, {"--beyond-domain"});
        CHECK(c.run.exit_code == 2);
        CHECK(test::lines_of(c.run.err).size() == 1);
        CHECK(c.run.err.find("--beyond-domain") != std::string::npos);
        CHECK(c.report.is_null()); // nothing written
        const test::RunResult help = test::run_onlab({"check", "--help"});
        CHECK(help.out.find("--beyond-domain") != std::string::npos);
        CHECK(help.out.find("sigma > 1e6") != std::string::npos);
    }
}
