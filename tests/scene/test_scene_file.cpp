// Scene files, and what a frame creates: only the programs and tables its materials need.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "brdf/models.h"
#include "base/errors.h"
#include "scene/scene_file.h"
#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

json report_of(const std::vector<std::string>& args, const test::TempDir& dir)
{
    std::vector<std::string> a = {"render",
                                  "--size",
                                  "320x180",
                                  "--out",
                                  (dir / "x.png").string(),
                                  "--report",
                                  (dir / "r.json").string()};
    a.insert(a.end(), args.begin(), args.end());
    const test::RunResult r = test::run_onlab(a);
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return json::parse(test::read_file(dir / "r.json"));
}

fs::path scene(const std::string& name) { return test::source_dir() / "scenes" / name; }

} // namespace

TEST_SUITE("scene")
{
    TEST_CASE("a Lambert scene creates one program and no texture, and one LUT sphere adds one of each")
    {
        const test::TempDir dir("scene_lambert");
        const json a = report_of({"--scene", scene("lambert.json").string()}, dir);
        CHECK(a["programs"].size() == 1);
        CHECK(a["programs"][0]["defines"] == json::array({"ONLAB_MODEL 0"}));
        CHECK(a["textures"].empty());
        CHECK(a["spheres"] == 2);
        const json b = report_of({"--scene", scene("lambert-and-lut.json").string()}, dir);
        CHECK(b["programs"].size() == 2);
        REQUIRE(b["textures"].size() == 1);
        CHECK(b["textures"][0]["bytes"] == 512 * 512 * 4);
        CHECK(b["spheres"] == 3);
        // Tessellation follows each sphere's size on screen: the small one has fewer segments.
        CHECK(b["meshes"].size() == 3);
        CHECK(b["materials"][2]["model"] == "on-simple+lut");
        CHECK(b["materials"][2]["why"] == "lambert-and-lut.json objects[2]");
        // The scene's table size, and --lut-size over it, even when given as the default value.
        const std::string sized = (dir / "sized.json").string();
        std::ofstream(sized) << "{\"lut_size\": 64, \"objects\": [{\"type\": \"sphere\", "
                                "\"center\": [0.5, 0.5], \"radius\": 0.3, \"material\": "
                                "{\"model\": \"on-simple\", \"lut\": true}}]}";
        CHECK(report_of({"--scene", sized}, dir)["textures"][0]["bytes"] == 64 * 64 * 4);
        CHECK(report_of({"--scene", sized, "--lut-size", "512"}, dir)["textures"][0]["bytes"] ==
              512 * 512 * 4);
    }

    TEST_CASE("the report of every preset lists one program per model and one table per LUT kind")
    {
        const test::TempDir dir("scene_presets");
        for (const char* name : {"default.json", "moon.json", "grazing.json"}) {
            CAPTURE(name);
            const GridScene s = load_scene(scene(name));
            const json r = report_of({"--scene", scene(name).string()}, dir);
            std::set<int> ids;
            bool lut = false;
            for (const Model& m : s.rows) {
                ids.insert(int(m.id));
                lut |= m.uses_onlab_lut();
            }
            CHECK(r["programs"].size() == ids.size());
            CHECK(r["textures"].size() == (lut ? 1u : 0u));
            CHECK(r["spheres"] == s.rows.size() * s.sigmas.size());
        }
        // --models/--sigmas give a report as well, each material saying where it came from.
        const json r = report_of({"--models", "lambert,on-full", "--sigmas", "0,1"}, dir);
        CHECK(r["programs"].size() == 2);
        CHECK(r["materials"][3]["why"] == "--models row 1, sigma column 1");
    }

    TEST_CASE("scenes/default.json is the default grid: the same pixels")
    {
        const test::TempDir dir("scene_default");
        REQUIRE(test::run_onlab({"render", "--size", "480x270", "--out", (dir / "a.png").string()})
                    .exit_code == 0);
        REQUIRE(test::run_onlab({"render", "--size", "480x270", "--out", (dir / "b.png").string(),
                                 "--scene", scene("default.json").string()})
                    .exit_code == 0);
        const test::Comparison c =
            test::compare_images(dir / "a.png", dir / "b.png", dir / "d.png");
        CHECK(c.message.rfind("max error 0 ", 0) == 0);
    }

    TEST_CASE("a malformed scene gets one line naming the file, the field and the value")
    {
        const test::TempDir dir("scene_bad");
        const auto refused = [&](const std::string& text, const std::string& expected) {
            std::ofstream(dir / "bad.json") << text;
            const test::RunResult r = test::run_onlab({"render", "--out", (dir / "x.png").string(),
                                                       "--scene", (dir / "bad.json").string()});
            CAPTURE(r.err);
            CHECK(r.exit_code == 2);
            CHECK(test::lines_of(r.err).size() == 1);
            CHECK(r.err.find("bad.json: ") != std::string::npos);
            CHECK(r.err.find(expected) != std::string::npos);
            CHECK_FALSE(fs::exists(dir / "x.png"));
        };
        const std::string sphere = R"({"type": "sphere", "center": [0.5, 0.5], "radius": 0.2, )";
        refused("{ \"objects\": [ }", "not valid JSON");
        refused(R"({"objects": [], "colour": 1})", "$.colour: unknown key (1)");
        refused(R"({"objects": []})", "$.objects: expected a non-empty list");
        refused(R"({"objects": [)" + sphere + R"("material": {"model": "oren"}}]})",
                "$.objects[0].material.model: unknown model 'oren'");
        refused(R"({"objects": [)" + sphere + R"("material": {"model": "lambert", "sigma": -1}}]})",
                "$.objects[0].material.sigma: must be within [0, 1e+06] (-1)");
        refused(R"({"objects": [)" + sphere + R"("material": {"model": "on-full", "lut": true}}]})",
                "$.objects[0].material.lut: on-full has no lookup-table mode (true)");
        refused(R"({"objects": [{"type": "grid", "rows": ["lambert"], "sigmas": ["a"]}]})",
                "$.objects[0].sigmas[0]: expected a number (\"a\")");
        refused(R"({"objects": [{"type": "grid", "rows": ["lambert"], "sigmas": [1e400]}]})",
                "a number out of range");
        refused(R"({"objects": [], "co\nlour": 1})", R"($.co\nlour: unknown key (1))");
        refused(R"({"objects": [{"type": "cube"}]})",
                "$.objects[0].type: expected \"grid\" or \"sphere\"");
        refused(
            R"({"light": {"theta_deg": 200}, "objects": [{"type": "grid", "rows": ["lambert"], "sigmas": [0]}]})",
            "$.light.theta_deg: must be within [0, 180] (200)");
        refused(R"({"objects": [)" + sphere +
                    R"("material": {"model": "lambert", "rho": [1, 2, 0]}}]})",
                "$.objects[0].material.rho[1]: must be within [0, 1] (2)");
        const test::RunResult r = test::run_onlab(
            {"render", "--scene", scene("moon.json").string(), "--models", "lambert"});
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("--models with --scene") != std::string::npos);
        CHECK(test::run_onlab({"render", "--scene", (dir / "missing.json").string()}).exit_code ==
              2);
    }
}

TEST_SUITE("scene")
{
    TEST_CASE("the error budget: on-full at E = 0, lambert at a large E, and every choice within E")
    {
        const test::TempDir dir("budget");
        const auto models_at = [&](const std::string& e) {
            const json r = report_of(
                {"--models", "on-full", "--sigmas", "0,0.1,0.3,0.6,1.0", "--max-error", e}, dir);
            std::vector<std::string> out;
            for (const json& m : r["materials"])
                out.push_back(m["model"]);
            return std::make_pair(out, r);
        };
        for (const std::string& m : models_at("0").first)
            CHECK(m == "on-full");
        const auto large = models_at("10").first;
        CHECK(large[0] == "lambert");
        CHECK(large[1] == "lambert");

        // Each choice checked against an independent measure: its error against on-full in
        // double over a 64 x 64 sampling of the sphere's visible disc, at its sigma and the
        // default light (45 deg). The table sampled 24 x 24 through the GLSL, so its maximum may
        // sit a little below this denser one: 10% slack.
        for (const double budget : {0.02, 0.05, 0.1}) {
            const auto [models, report] = models_at(std::to_string(budget));
            const double t = 45 * M_PI / 180;
            const glm::dvec3 light(std::sin(t), 0, std::cos(t)), view(0, 0, 1);
            for (size_t k = 0; k < models.size(); ++k) {
                const Model chosen = parse_model(models[k]);
                const double sigma = report["materials"][k]["sigma"];
                double worst = 0;
                for (int i = 0; i < 64; ++i)
                    for (int j = 0; j < 64; ++j) {
                        const double x = (i + 0.5) / 32 - 1, y = (j + 0.5) / 32 - 1;
                        if (x * x + y * y >= 1)
                            continue;
                        const glm::dvec3 n(x, y, std::sqrt(1 - x * x - y * y));
                        worst = std::max(
                            worst, M_PI * std::abs(evaluate(chosen, n, light, view, sigma, 1.0) -
                                                   evaluate(parse_model("on-full"), n, light, view,
                                                            sigma, 1.0)));
                    }
                CAPTURE(budget);
                CAPTURE(models[k]);
                CAPTURE(sigma);
                CHECK(worst <= budget * 1.1 + 1e-6);
                CHECK(report["materials"][k]["why"].get<std::string>().find("error budget") == 0);
            }
        }
    }

    TEST_CASE("a missing or malformed error table, or a negative budget, is refused")
    {
        const test::TempDir dir("budget_bad");
        std::ofstream(dir / "t.json") << R"({"sigmas": [0]})";
        for (const auto& extra : std::vector<std::vector<std::string>>{
                 {"--max-error", "-1"},
                 {"--max-error", "0.1", "--error-table", (dir / "t.json").string()},
                 {"--max-error", "0.1", "--error-table", (dir / "none.json").string()}}) {
            std::vector<std::string> args = {"render", "--out", (dir / "x.png").string()};
            args.insert(args.end(), extra.begin(), extra.end());
            const test::RunResult r = test::run_onlab(args);
            CHECK(r.exit_code == 2);
            CHECK(test::lines_of(r.err).size() == 1);
            CHECK_FALSE(fs::exists(dir / "x.png"));
        }
    }
}
