// `onlab check` on the gallery of flawed shaders (tests/data/user/flawed) and on onlab's own models
// as user files: for each, the closest model, the scale, the mapping law, the regions that break
// and the verdict with its exit code. Every expected figure comes from the flaw itself (each
// file's comment gives the reasoning), not from a run. Bad input: one line, exit 2, no file.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <set>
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

std::string gallery(const std::string& name)
{
    return (test::source_dir() / "tests/data/user/flawed" / (name + ".glsl")).string();
}

double against(const json& report, const std::string& model)
{
    for (const json& a : report["against"])
        if (a["model"] == model)
            return a["max"].get<double>();
    FAIL("no model " << model);
    return 0;
}

// The regions that break (any NaN, Inf or negative value) are exactly `breaking`.
void check_breaking_regions(const json& report, const std::set<std::string>& breaking)
{
    REQUIRE(report["regions"].size() > 0);
    for (const json& r : report["regions"]) {
        const std::string name = r["region"];
        CAPTURE(name);
        const bool breaks =
            r["nan"].get<int>() + r["inf"].get<int>() + r["negative"].get<int>() > 0;
        CHECK(breaks == (breaking.count(name) > 0));
    }
}

// Each region of `breaking` has a NaN, Inf or negative value, each of `clean` none.
void check_regions(const json& report, const std::set<std::string>& breaking,
                   const std::set<std::string>& clean)
{
    for (const std::string& name : breaking) {
        CAPTURE(name);
        const json& r = region(report, name);
        CHECK(r["nan"].get<int>() + r["inf"].get<int>() + r["negative"].get<int>() > 0);
    }
    for (const std::string& name : clean) {
        CAPTURE(name);
        const json& r = region(report, name);
        CHECK(r["nan"].get<int>() + r["inf"].get<int>() + r["negative"].get<int>() == 0);
    }
}

// The scale and the law of a shader with no mistake in either.
void check_no_scale_or_mapping_mistake(const json& r)
{
    CHECK(r["scale"].get<double>() == doctest::Approx(1).epsilon(1e-3));
    CHECK(r["mapping_law"]["p"].get<double>() == doctest::Approx(1).epsilon(0.01));
    CHECK(r["mapping_law"]["c"].get<double>() == doctest::Approx(1).epsilon(0.01));
}

} // namespace

TEST_SUITE("check")
{
    TEST_CASE("check: onlab's own models as user files are within 1e-6 of their built-ins")
    {
        for (const std::string model : {"lambert", "on-full", "on-simple", "eon"}) {
            CAPTURE(model);
            const std::string path = (test::source_dir() / "tests/data/user" / (model + ".glsl"));
            // The verdict covers the extreme regions, where "N.L, N.V a few ULP above 1" gives the
            // shader vectors a few 2^-24 longer than the reference's: a value that much off, ~1e-6
            // (docs/check.md, the verdict). The dense grid is within 1e-6.
            const Checked c = check(path, {"--against", model, "--tolerance", "2e-6"});
            CHECK(c.run.exit_code == 0);
            CHECK(c.report["closest"] == model);
            CHECK(c.report["verdict"] == "pass");
            CHECK(against(c.report, model) <= 1e-6);
            for (const json& a : c.report["against"])
                if (a["model"] == model)
                    CHECK(a["region_max"].get<double>() <= 2e-6);
            check_no_scale_or_mapping_mistake(c.report);
        }
    }

    TEST_CASE("check: no 1/pi is on-simple at scale 1/pi, and fails against it")
    {
        const Checked c = check(gallery("no_inv_pi"), {"--against", "on-simple"});
        CHECK(c.run.exit_code == 1);
        CHECK(c.report["verdict"] == "fail");
        CHECK(c.report["closest"] == "on-simple");
        CHECK(c.report["scale"].get<double>() == doctest::Approx(1 / kPi).epsilon(1e-3));
        // pi times on-simple at every sigma: after the scale, sigma itself fits exactly.
        CHECK(c.report["mapping_law"]["p"].get<double>() == doctest::Approx(1).epsilon(0.01));
        CHECK(c.report["mapping_law"]["c"].get<double>() == doctest::Approx(1).epsilon(0.01));
        // Stable where on-simple's eq. 47 is: cosines clamped, max(s, 0), cos(beta) >= N.L > 0
        // in the one division (a denormal N.L is 0 on llvmpipe, which flushes them).
        check_breaking_regions(c.report, {});
        // At sigma = 0 and normal incidence: pi times Lambert's 1, so pi - 1 off.
        CHECK(c.report["sigma0_vs_lambert_max"].get<double>() ==
              doctest::Approx(kPi - 1).epsilon(1e-4));
        CHECK(c.report["albedo_max"].get<double>() > 3); // pi times an albedo of ~1
        for (const json& a : c.report["albedo"])         // above 1 (by ~2) at every theta_i
            CHECK(a["exceeds_1_at_theta_i_deg"].size() == 9);
        CHECK(c.report["nonfinite"] == 0);
        CHECK(c.report["negative"] == 0);
    }

    TEST_CASE("check: sigma^2 for sigma is on-simple under sigma' = sigma^2")
    {
        const Checked c = check(gallery("sigma_squared"), {"--against", "on-simple"});
        CHECK(c.run.exit_code == 1);
        CHECK(c.report["closest"] == "on-simple");
        CHECK(c.report["scale"].get<double>() == doctest::Approx(1).epsilon(1e-3));
        CHECK(c.report["mapping_law"]["p"].get<double>() == doctest::Approx(2).epsilon(0.01));
        CHECK(c.report["mapping_law"]["c"].get<double>() == doctest::Approx(1).epsilon(0.01));
        for (const json& m : c.report["mapping"]) {
            const double s = m["sigma"].get<double>();
            if (s >= 0.1)
                CHECK(m["best_sigma"].get<double>() == doctest::Approx(s * s).epsilon(1e-3));
        }
        CHECK(c.report["sigma0_vs_lambert_max"].get<double>() < 1e-6); // 0^2 is 0
        // no_inv_pi's eq. 47 at sigma^2 (sigma^2 past float's range is clamped by min(., 1e30)
        // after it overflows to inf): every region clean.
        check_breaking_regions(c.report, {});
    }

    TEST_CASE("check: the footnote's 0.57 is on-simple-057, and fails against on-simple")
    {
        const Checked c = check(gallery("footnote_057"), {"--against", "on-simple"});
        CHECK(c.run.exit_code == 1);
        CHECK(c.report["closest"] == "on-simple-057");
        check_no_scale_or_mapping_mistake(c.report);
        check_breaking_regions(c.report, {}); // eq. 47's form: as no_inv_pi
        // The extreme regions bound the verdict too (docs/check.md: the copies' 2e-6).
        const Checked same =
            check(gallery("footnote_057"), {"--against", "on-simple-057", "--tolerance", "2e-6"});
        CHECK(same.run.exit_code == 0);
        CHECK(same.report["verdict"] == "pass");
    }

    TEST_CASE("check: cos(phi) as dot(l, v) is off on-simple by B/4 at 45 deg, phi = 90 deg")
    {
        const Checked c = check(gallery("dot_lv"), {"--against", "on-simple"});
        CHECK(c.run.exit_code == 1);
        // The A term, the bulk, is eq. 47's: only B's cosine is wrong.
        CHECK(c.report["closest"] == "on-simple");
        // B at sigma = pi/2 is 0.45 * 2.467 / 2.557 = 0.4342; B/4 = 0.1085.
        CHECK(against(c.report, "on-simple") >= 0.108);
        // theta_i = 90 deg on the grid: N.L = cos(pi/2) = 6e-17 passes the N.L > 0 test, acos of
        // it is float(pi/2), above pi/2, and tan of that is negative.
        CHECK(c.report["negative"].get<int>() > 0);
        // The flaw only adds (cos theta_i cos theta_r >= 0 inside max(0, .), B >= 0): the values
        // are at least on-simple's, so the best scale is at most 1, and near it (A, the bulk, is
        // right; the extra term is at most B/4 relative at half the points).
        const double scale = c.report["scale"].get<double>();
        CHECK(scale <= 1);
        CHECK(scale > 0.95);
        // Not a roughness mistake: no sigma' fits better than sigma itself, which competes.
        CHECK(c.report["mapping_law"]["p"].get<double>() == doctest::Approx(1).epsilon(0.01));
        CHECK(c.report["mapping_law"]["c"].get<double>() == doctest::Approx(1).epsilon(0.01));
        // Every region clean: theta = 90 deg there is N.L = 0 exactly (refused by the N.L <= 0
        // test), and the acos is of clamped cosines. The flaw shows as error there: the rho
        // region holds theta_i = theta_r = 45 deg, phi = 90 deg, sigma = pi/2, so B/4 = 0.1085.
        check_breaking_regions(c.report, {});
        CHECK(region(c.report, "rho = 0 and rho = 1")["worst_away"].get<double>() >= 0.108);
    }

    TEST_CASE("check: no max(0, cos phi) goes negative in back-scatter")
    {
        const Checked c = check(gallery("no_max_cos_phi"), {"--against", "on-simple"});
        CHECK(c.run.exit_code == 1);
        // The model written, or the full model's L1, whose cos(phi) term keeps both signs as the
        // flawed eq. 47 now does.
        CHECK((c.report["closest"] == "on-simple" || c.report["closest"] == "on-full-l1"));
        CHECK(c.report["mapping_law"]["p"].get<double>() == doctest::Approx(1).epsilon(0.01));
        // sigma = pi/2, theta_i = theta_r = 60 deg, phi = pi: A = 0.56 < B sin(a) tan(b) = 0.65.
        // Every probe of the L1 < 0 region: there cos(phi) < 0, and eq. 47's A + B cos(phi)
        // sin(alpha) tan(beta) is at most L1 = C1 + cos(phi) C2 tan(beta) + (1 - |cos phi|) C3
        // tan((alpha + beta)/2) < 0 (C1 = A, C2 = B (sin(alpha) - (2 beta/pi)^3) <= B sin(alpha),
        // C3's term >= 0).
        const json& l1 = region(c.report, "L1 negative (sigma > 0.66, grazing back-scatter)");
        CHECK(l1["negative"] == l1["probes"]);
        CHECK(c.report["negative"].get<int>() > 0);
        // Back-scatter at sigma = pi/2 (or 10), theta 60/60, phi = pi is in the sigma, phi and
        // rho regions; where both graze, B cos(phi) tan(beta) runs to -inf. A direction along the
        // normal makes sin(theta) and so the cos(phi) term 0: those regions stay clean.
        check_regions(c.report,
                      {"L1 negative (sigma > 0.66, grazing back-scatter)", "sigma extremes",
                       "phi = 0, pi and outside [0, 2 pi]", "rho = 0 and rho = 1",
                       "both grazing (beta -> pi/2)"},
                      {"view along the normal", "light along the normal", "both along the normal"});
        // Not a scale or roughness mistake: the closest models share A and the cos(phi) term
        // (on-full-l1 differs by its C3 and (2 beta/pi)^3 alone), and sigma itself competes.
        CHECK(c.report["scale"].get<double>() == doctest::Approx(1).epsilon(0.01));
        CHECK(c.report["mapping_law"]["c"].get<double>() == doctest::Approx(1).epsilon(0.01));
    }

    TEST_CASE("check: acos of an unclamped dot breaks where N.L exceeds 1")
    {
        const Checked c =
            check(gallery("acos_unclamped"), {"--against", "on-full", "--tolerance", "1e-6"});
        CHECK(c.report["closest"] == "on-full");
        check_no_scale_or_mapping_mistake(c.report);
        // acos(x > 1) is undefined: NaN on IEEE hardware, whatever the approximation gives on
        // llvmpipe, where no angle of that cosine is right.
        const json& ulp = region(c.report, "N.L, N.V a few ULP above 1");
        CHECK((ulp["nan"].get<int>() > 0 || std::max(ulp["worst_away"].get<double>(),
                                                     ulp["worst_grazing"].get<double>()) > 0.5));
        // acos in float near 1: cos rounded to 2^-24 leaves theta uncertain by ~2^-24 / sin(theta)
        // (6e-5 rad at theta = 1e-3, a grid point), far over the copies' 1e-6.
        CHECK(c.run.exit_code == 1);
        CHECK(c.report["verdict"] == "fail");
    }

    TEST_CASE("check: tan(beta) unbounded errs where both directions graze")
    {
        const Checked c =
            check(gallery("tan_beta_unbounded"), {"--against", "on-full", "--tolerance", "1e-6"});
        CHECK(c.report["closest"] == "on-full");
        check_no_scale_or_mapping_mistake(c.report);
        // pi/2 - beta = 1e-7 rounds to float with ~30% error, tan(beta) with it: C2's term
        // (0.43 at sigma = pi/2) then 0.3 * 0.43 = 0.13 off.
        const json& both = region(c.report, "both grazing (beta -> pi/2)");
        CHECK(both["worst_grazing"].get<double>() > 0.05);
        CHECK(c.run.exit_code == 1); // acos near the normal, as above
    }

    TEST_CASE("check: the chapter's unnormalised gamma is chapter-full, not on-full-l1")
    {
        const Checked c = check(gallery("chapter_gamma"), {"--against", "on-full-l1"});
        CHECK(c.run.exit_code == 1);
        // chapter-full differs from this file only by pi = 3.14159 and its unclamped acos.
        CHECK(c.report["closest"] == "chapter-full");
        check_no_scale_or_mapping_mistake(c.report);
        // theta_i = theta_r = 45, phi = 0, sigma = pi/2: gamma = 1/2 for cos(phi) = 1 halves
        // C2's term (0.707 * 0.307 * 1 / 2 = 0.108) and adds C3's (0.003).
        CHECK(against(c.report, "on-full-l1") >= 0.1);
        // Clamped cosines, |gamma| <= 1 and the sum clamped at 0: every region clean.
        check_breaking_regions(c.report, {});
    }

    TEST_CASE("check: a built-in model by name, and its report's keys, Markdown and image")
    {
        test::TempDir dir("check-files");
        const std::string md = (dir / "r.md").string(), png = (dir / "r.png").string();
        const Checked c = check("on-simple-057", {"--markdown", md, "--image", png});
        CHECK(test::read_file(md).rfind("# onlab check on-simple-057\n", 0) == 0);
        CHECK(test::read_file(md) == c.run.out); // the same report, to stdout and to the file
        CHECK(test::subimages_of(png) == 1);
        CHECK(c.run.exit_code == 0);
        for (const char* key : {"closest", "scale", "sigma0_vs_lambert_max", "against", "mapping",
                                "mapping_law", "reciprocity_max", "nonfinite", "negative",
                                "albedo_max", "cost_ratio_to_lambert", "verdict"})
            CHECK_MESSAGE(c.report.contains(key), key);
        CHECK(c.report["verdict"].is_null());
        CHECK(c.report["closest"] == "on-simple-057");
    }

    TEST_CASE("check: the cost is frame-time ratios from one bench run")
    {
        test::TempDir dir("check-cost");
        const test::RunResult r =
            test::run_onlab({"check", "lambert", "--json", (dir / "r.json").string()});
        REQUIRE(r.exit_code == 0);
        const json report = json::parse(test::read_file(dir / "r.json"));
        // lambert is its own closest model and the ratios' unit: one bench row, both ratios 1.
        CHECK(report["closest"] == "lambert");
        CHECK(report["cost_ratio_to_lambert"].get<double>() == 1);
        CHECK(report["cost_ratio_to_closest"].get<double>() == 1);
        // The shading's own ratio (above the unlit floor): lambert's over lambert's, where the
        // frames show it beyond the floor's noise.
        CHECK((report["cost_shading_ratio_to_lambert"].is_null() ||
               report["cost_shading_ratio_to_lambert"].get<double>() == 1));
        CHECK(r.out.find("the unlit floor included") != std::string::npos);
        // A user file's rows are timed too (no bound on the figure: a timing, not a test).
        const test::RunResult u = test::run_onlab(
            {"check", (test::source_dir() / "tests/data/user/on-full.glsl").string(), "--json",
             (dir / "u.json").string()});
        REQUIRE(u.exit_code == 0);
        const json user = json::parse(test::read_file(dir / "u.json"));
        CHECK(user["cost_ratio_to_lambert"].is_number());
        CHECK(user["cost_note"].is_null());
    }

    TEST_CASE("check: bad input is one line, exit 2, and nothing written")
    {
        test::TempDir dir("check-bad");
        const std::string out = (dir / "r.json").string(), md = (dir / "r.md").string();
        const std::string broken = (dir / "broken.glsl").string();
        {
            std::FILE* f = std::fopen(broken.c_str(), "w");
            std::fputs("vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n{\n"
                       "    return rho * undeclared;\n}\n",
                       f);
            std::fclose(f);
        }
        const std::vector<std::vector<std::string>> cases = {
            {"check", (dir / "missing.glsl").string()},
            {"check", broken},
            {"check", gallery("no_inv_pi"), "--param", "nope=1"},
            {"check", gallery("no_inv_pi"), "--against", "on-simple+lut"},
            {"check", gallery("no_inv_pi"), "--against", "on-simple", "--tolerance", "-1"},
            {"check", gallery("no_inv_pi"), "--tolerance", "1e-3"}, // no --against: bounds nothing
            {"check", "on-full", "--param", "k=1"},
        };
        for (std::vector<std::string> args : cases) {
            CAPTURE(args[1]);
            args.insert(args.end(), {"--no-cost", "--json", out, "--markdown", md});
            const test::RunResult r = test::run_onlab(args);
            CHECK(r.exit_code == 2);
            CHECK(test::lines_of(r.err).size() == 1);
            CHECK_FALSE(std::filesystem::exists(out));
            CHECK_FALSE(std::filesystem::exists(md));
        }
        const test::RunResult r = test::run_onlab({"check", broken, "--no-cost"});
        CHECK(r.err.find(broken + ":3:") != std::string::npos); // the user's file and line
        const test::RunResult alone =
            test::run_onlab({"check", gallery("no_inv_pi"), "--tolerance", "1"});
        CHECK(alone.err.find("--tolerance '1'") != std::string::npos);
        CHECK(alone.err.find("--against") != std::string::npos);
    }

    TEST_CASE("check: its help names the positional once, and the rows above one another")
    {
        const test::RunResult r = test::run_onlab({"check", "--help"});
        CHECK(r.exit_code == 0);
        CHECK(r.out.find("PATH PATH") == std::string::npos);
        CHECK(r.out.find("PATH TEXT") == std::string::npos);
        CHECK(r.out.find("PATH") != std::string::npos);
        CHECK(r.out.find("row above the closest model's") != std::string::npos);
        CHECK(r.out.find("row beside the closest") == std::string::npos);
    }
}
