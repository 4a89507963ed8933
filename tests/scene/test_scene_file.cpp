// Scene files, and what a frame creates: only the programs and tables its materials need.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "base/errors.h"
#include "base/numbers.h"
#include "brdf/models.h"
#include "scene/layout.h"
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

// parse_scene's refusal of `text` (as t.json), or "" if it takes it.
std::string refusal(const std::string& text)
{
    std::istringstream in(text);
    try {
        parse_scene(in, "t.json");
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

// The first ```json block of scenes/README.md.
std::string readme_example()
{
    const std::string readme = test::read_file(test::source_dir() / "scenes/README.md");
    const size_t start = readme.find("```json\n");
    REQUIRE(start != std::string::npos);
    const size_t body = start + 8;
    return readme.substr(body, readme.find("```", body) - body);
}

} // namespace

TEST_SUITE("scene")
{
    TEST_CASE(
        "a Lambert scene creates one program and no texture, and one LUT sphere adds one of each")
    {
        const test::TempDir dir("scene_lambert");
        const json a = report_of({"--scene", scene("lambert.json").string()}, dir);
        CHECK(a["programs"].size() == 1);
        CHECK(a["programs"][0]["defines"] == json::array({"ONLAB_IMPOSTOR", "ONLAB_MODEL 0"}));
        CHECK(a["textures"].empty());
        CHECK(a["spheres"] == 2);
        const json b = report_of({"--scene", scene("lambert-and-lut.json").string()}, dir);
        CHECK(b["programs"].size() == 2);
        REQUIRE(b["textures"].size() == 1);
        CHECK(b["textures"][0]["bytes"] == 512 * 512 * 4);
        CHECK(b["spheres"] == 3);
        // One instanced draw per run of a program: both Lambert spheres in one. The LUT sphere's
        // program has the switch compiled in as a constant: none of on-simple's other side.
        REQUIRE(b["draws"].size() == 2);
        CHECK(b["draws"][0]["program"] == "lambert");
        CHECK(b["draws"][0]["instances"] == 2);
        CHECK(b["programs"][1]["defines"] ==
              json::array({"ONLAB_IMPOSTOR", "ONLAB_MODEL 3", "ONLAB_USE_LUT 1"}));
        CHECK(b["draws"][1]["program"] == "on-simple+lut");
        CHECK(b["draws"][1]["instances"] == 1);
        CHECK(b["bytes"]["instances"] == 3 * 13 * 4); // 13 floats a sphere
        CHECK(b["bytes"]["textures"] == 512 * 512 * 4);
        CHECK(b["meshes"].empty());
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

    TEST_CASE("the report of every preset lists one program per model and LUT switch, and one "
              "table per LUT kind")
    {
        const test::TempDir dir("scene_presets");
        for (const char* name : {"default.json", "moon.json", "grazing.json"}) {
            CAPTURE(name);
            const GridScene s = load_scene(scene(name));
            const json r = report_of({"--scene", scene(name).string()}, dir);
            std::set<std::string> names; // "on-simple" and "on-simple+lut" are two programs
            bool lut = false;
            for (const Model& m : s.rows) {
                names.insert(m.name());
                lut |= m.uses_onlab_lut() || m.uses_full_lut();
            }
            REQUIRE(r["programs"].size() == names.size());
            for (const json& p : r["programs"])
                CHECK(names.count(p["name"].get<std::string>()) == 1);
            // And the tiles' table of sigmas, where the grid's cells are small enough for them.
            const bool tiles = r["geometry"].get<std::string>().rfind("impostor tiles", 0) == 0;
            CHECK(r["textures"].size() == (lut ? 1u : 0u) + (tiles ? 1u : 0u));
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
        refused(R"({"objects": [)" + sphere + R"("material": {"model": "fujii", "lut": true}}]})",
                "$.objects[0].material.lut: fujii has no lookup-table mode (true)");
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
            const double t = 45 * kPi / 180;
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
                            worst, kPi * std::abs(evaluate(chosen, n, light, view, sigma, 1.0) -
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

TEST_SUITE("scene")
{
    TEST_CASE("every rule of scenes/README.md: a scene breaking it is refused naming the field")
    {
        // A good grid and sphere, each broken one field at a time below.
        const std::string grid = R"({"type": "grid", "rows": ["lambert"], "sigmas": [0]})";
        const std::string sphere = R"({"type": "sphere", "center": [0.5, 0.5], "radius": 0.2, )"
                                   R"("material": {"model": "lambert"}})";
        const auto with = [&](const std::string& keys) {
            return "{" + keys + (keys.empty() ? "" : ", ") + R"("objects": [)" + grid + "]}";
        };
        const auto objects = [](const std::string& list) {
            return R"({"objects": [)" + list + "]}";
        };
        const auto in_grid = [&](const std::string& keys) {
            return objects(R"({"type": "grid", )" + keys + "}");
        };
        const auto in_sphere = [&](const std::string& keys) {
            return objects(R"({"type": "sphere", )" + keys + "}");
        };
        const std::string place = R"("center": [0.5, 0.5], "radius": 0.2, )";
        const auto in_material = [&](const std::string& keys) {
            return in_sphere(place + R"("material": {)" + keys + "}");
        };
        const std::vector<std::pair<std::string, std::string>> cases = {
            // the file
            {"{ \"objects\": [ }", "t.json: not valid JSON"},
            {objects(R"({"type": "grid", "rows": ["lambert"], "sigmas": [1e400]})"),
             "t.json: a number out of range"},
            // $
            {"[1]", "t.json: $: expected an object ([1])"},
            {with(R"("colour": 1)"), "t.json: $.colour: unknown key (1)"},
            {with(R"("description": 3)"), "$.description: expected a string (free text) (3)"},
            // light
            {with(R"("light": 45)"), "$.light: expected an object (45)"},
            {with(R"("light": {"theta": 45})"), "$.light.theta: unknown key (did you mean "
                                                "'theta_deg'?) (45)"},
            {with(R"("light": {"theta_deg": "high"})"), "$.light.theta_deg: expected a number"},
            {with(R"("light": {"theta_deg": -1})"), "$.light.theta_deg: must be within [0, 180]"},
            {with(R"("light": {"theta_deg": 181})"), "$.light.theta_deg: must be within [0, 180]"},
            {with(R"("light": {"phi_deg": -361})"), "$.light.phi_deg: must be within [-360, 360]"},
            {with(R"("light": {"phi_deg": 361})"), "$.light.phi_deg: must be within [-360, 360]"},
            // camera
            {with(R"("camera": [0, 0])"), "$.camera: expected an object"},
            {with(R"("camera": {"roll_deg": 0})"), "$.camera.roll_deg: unknown key"},
            {with(R"("camera": {"yaw_deg": 361})"), "$.camera.yaw_deg: must be within [-360, 360]"},
            {with(R"("camera": {"pitch_deg": 90})"),
             "$.camera.pitch_deg: must be within [-89, 89]"},
            {with(R"("camera": {"pitch_deg": -90})"),
             "$.camera.pitch_deg: must be within [-89, 89]"},
            // labels, lut_size
            {with(R"("labels": "yes")"), "$.labels: expected true or false (\"yes\")"},
            {with(R"("lut_size": 1)"), "$.lut_size: must be within [2, 8192] (1)"},
            {with(R"("lut_size": 8193)"), "$.lut_size: must be within [2, 8192]"},
            {with(R"("lut_size": 64.5)"), "$.lut_size: expected a whole number (64.5)"},
            // objects
            {"{}", "$.objects: expected a non-empty list of objects"},
            {R"({"objects": []})", "$.objects: expected a non-empty list of objects ([])"},
            {R"({"objects": {"type": "grid"}})", "$.objects: expected a non-empty list"},
            {objects("1"), "$.objects[0]: expected an object with a \"type\" of \"grid\" or "
                           "\"sphere\" (1)"},
            {objects(R"({"rows": ["lambert"]})"), "$.objects[0]: expected an object with a "
                                                  "\"type\""},
            {objects(R"({"type": 1})"), "$.objects[0]: expected an object with a \"type\""},
            {objects(R"({"type": "cube"})"), "$.objects[0].type: expected \"grid\" or "
                                             "\"sphere\" (\"cube\")"},
            // grid
            {in_grid(R"("rows": ["lambert"], "sigma": [0])"),
             "$.objects[0].sigma: unknown key (did you mean 'sigmas'?) ([0])"},
            {objects(grid + ", " + grid), "$.objects[1]: a scene has at most one grid"},
            {in_grid(R"("sigmas": [0])"), "$.objects[0].rows: expected a non-empty list of models"},
            {in_grid(R"("rows": [], "sigmas": [0])"), "$.objects[0].rows: expected a non-empty"},
            {in_grid(R"("rows": "lambert", "sigmas": [0])"), "$.objects[0].rows: expected a "
                                                             "non-empty list"},
            {in_grid(R"("rows": [3], "sigmas": [0])"),
             "$.objects[0].rows[0]: expected a model name (3)"},
            {in_grid(R"("rows": ["lambert", "oren"], "sigmas": [0])"),
             "$.objects[0].rows[1]: unknown model 'oren'"},
            {in_grid(R"("rows": [{"lut": true}], "sigmas": [0])"),
             "$.objects[0].rows[0].model: missing"},
            {in_grid(R"("rows": [{"model": "lambert", "sigma": 1}], "sigmas": [0])"),
             "$.objects[0].rows[0].sigma: unknown key"},
            {in_grid(R"("rows": [{"model": "eon", "lut": true}], "sigmas": [0])"),
             "$.objects[0].rows[0].lut: eon has no lookup-table mode (true)"},
            {in_grid(R"("rows": [{"model": "on-simple", "lut": 1}], "sigmas": [0])"),
             "$.objects[0].rows[0].lut: expected true or false (1)"},
            {in_grid(R"("rows": ["lambert"])"),
             "$.objects[0].sigmas: expected a non-empty list of sigma (radians)"},
            {in_grid(R"("rows": ["lambert"], "sigmas": [])"), "$.objects[0].sigmas: expected a "
                                                              "non-empty list"},
            {in_grid(R"("rows": ["lambert"], "sigmas": [0, -1])"),
             "$.objects[0].sigmas[1]: must be within [0, 1e+06] (-1)"},
            {in_grid(R"("rows": ["lambert"], "sigmas": [2e6])"),
             "$.objects[0].sigmas[0]: must be within [0, 1e+06]"},
            {in_grid(R"("rows": ["lambert"], "sigmas": [0], "rho": 1.5)"),
             "$.objects[0].rho: must be within [0, 1] (1.5)"},
            {in_grid(R"("rows": ["lambert"], "sigmas": [0], "rho": [1, 1])"),
             "$.objects[0].rho: expected an albedo in [0, 1] or [r, g, b] ([1,1])"},
            {in_grid(R"("rows": ["lambert"], "sigmas": [0], "rho": "grey")"),
             "$.objects[0].rho: expected an albedo"},
            // sphere
            {in_sphere(place + R"("material": {"model": "lambert"}, "colour": 1)"),
             "$.objects[0].colour: unknown key"},
            {in_sphere(R"("radius": 0.2, "material": {"model": "lambert"})"),
             "$.objects[0].center: expected [x, y] in [0, 1] of the image, y down"},
            {in_sphere(R"("center": [0.5], "radius": 0.2, "material": {"model": "lambert"})"),
             "$.objects[0].center: expected [x, y]"},
            {in_sphere(R"("center": [1.5, 0.5], "radius": 0.2, "material": {"model": "lambert"})"),
             "$.objects[0].center[0]: must be within [0, 1] (1.5)"},
            {in_sphere(R"("center": [0.5, -0.1], "radius": 0.2, "material": {"model": "lambert"})"),
             "$.objects[0].center[1]: must be within [0, 1]"},
            {in_sphere(R"("center": [0.5, 0.5], "material": {"model": "lambert"})"),
             "$.objects[0].radius: missing"},
            {in_sphere(R"("center": [0.5, 0.5], "radius": 0, "material": {"model": "lambert"})"),
             "$.objects[0].radius: must be within [0.0001, 1] (0)"},
            {in_sphere(R"("center": [0.5, 0.5], "radius": 2, "material": {"model": "lambert"})"),
             "$.objects[0].radius: must be within [0.0001, 1]"},
            {in_sphere(R"("center": [0.5, 0.5], "radius": 0.2)"), "$.objects[0].material: missing"},
            {in_sphere(place + R"("material": "lambert")"),
             "$.objects[0].material: expected an object"},
            {in_material(R"("model": "lambert", "roughness": 1)"),
             "$.objects[0].material.roughness: unknown key"},
            {in_material(R"("sigma": 0.5)"), "$.objects[0].material.model: missing"},
            {in_material(R"("model": "on-ful")"),
             "$.objects[0].material.model: unknown model 'on-ful' (did you mean 'on-full'?)"},
            {in_material(R"("model": "lambert", "sigma": -1)"),
             "$.objects[0].material.sigma: must be within [0, 1e+06] (-1)"},
            {in_material(R"("model": "lambert", "sigma": 1000001)"),
             "$.objects[0].material.sigma: must be within [0, 1e+06]"},
            {in_material(R"("model": "lambert", "rho": [1, 2, 0])"),
             "$.objects[0].material.rho[1]: must be within [0, 1] (2)"},
            {in_material(R"("model": "chapter-full", "lut": true)"),
             "$.objects[0].material.lut: chapter-full has no lookup-table mode"},
            {in_material(R"("model": "on-simple", "lut": "yes")"),
             "$.objects[0].material.lut: expected true or false"},
        };
        for (const auto& [text, expected] : cases) {
            CAPTURE(text);
            const std::string message = refusal(text);
            CAPTURE(message);
            CHECK(message.rfind("t.json: ", 0) == 0);
            CHECK(message.find(expected) != std::string::npos);
            CHECK(message.find('\n') == std::string::npos);
        }
    }

    TEST_CASE("the rules' bounds are inclusive, and every key may be left out but the required")
    {
        for (const std::string& text : {
                 std::string(R"({"light": {"theta_deg": 0, "phi_deg": -360}, "camera": {"yaw_deg":
                     360, "pitch_deg": 89}, "lut_size": 2, "objects": [{"type": "grid", "rows":
                     [{"model": "on-simple-057", "lut": true}, "on-simple+lut", "unlit"],
                     "sigmas": [0, 1e6], "rho": [0, 1, 0.5]}]})"),
                 std::string(R"({"description": "", "light": {"theta_deg": 180, "phi_deg": 360},
                     "camera": {"pitch_deg": -89}, "labels": true, "lut_size": 8192, "objects":
                     [{"type": "sphere", "center": [0, 1], "radius": 1e-4, "material": {"model":
                     "chapter-simple", "lut": true, "sigma": 1e6, "rho": 0}}, {"type": "sphere",
                     "center": [1, 0], "radius": 1, "material": {"model": "on-full", "lut":
                     false}}]})"),
                 std::string(
                     R"({"objects": [{"type": "grid", "rows": ["eon"], "sigmas": [0.5]}]})"),
             }) {
            CAPTURE(text);
            CHECK(refusal(text) == "");
        }
        // What is left out takes the documented value.
        std::istringstream in(R"({"objects": [{"type": "grid", "rows": ["eon"], "sigmas": [0.5]},
            {"type": "sphere", "center": [0.5, 0.5], "radius": 0.1, "material": {"model": "eon"}}]})");
        const GridScene s = parse_scene(in, "t.json");
        CHECK(s.light_theta_deg == 45);
        CHECK(s.light_phi_deg == 135);
        CHECK(s.camera_yaw_deg == 0);
        CHECK(s.camera_pitch_deg == 0);
        CHECK(s.labels); // as render draws its images
        CHECK(s.lut_size == 512);
        CHECK(s.rho == glm::dvec3(0.8));
        REQUIRE(s.spheres.size() == 1);
        CHECK(s.spheres[0].sigma == 0);
        CHECK(s.spheres[0].rho == glm::dvec3(0.8));
        CHECK_FALSE(s.spheres[0].model.lut);
    }

    TEST_CASE("scenes/example.json is the README's example, and it renders")
    {
        const json readme = json::parse(readme_example());
        const json file = json::parse(test::read_file(scene("example.json")));
        CHECK(readme == file);
        const test::TempDir dir("scene_example");
        // By its bare name: the build-tree binary finds it among the source tree's scenes.
        const json r = report_of({"--scene", "example.json"}, dir);
        CHECK(r["spheres"] == 3 * 3 + 1);
    }

    TEST_CASE("no scene in scenes/ puts a sphere over another, or outside a 16:9 image")
    {
        for (const auto& entry : fs::directory_iterator(test::source_dir() / "scenes")) {
            if (entry.path().extension() != ".json")
                continue;
            GridScene s = load_scene(entry.path());
            for (const bool labels : {false, true})
                for (const auto& [w, h] :
                     std::vector<std::pair<int, int>>{{480, 270}, {1280, 720}, {1920, 1080}}) {
                    CAPTURE(entry.path().filename().string());
                    CAPTURE(labels);
                    CAPTURE(w);
                    s.labels = labels;
                    const std::vector<SphereDraw> d = scene_draws(s, Frame{w, h});
                    for (size_t i = 0; i < d.size(); ++i) {
                        CHECK(d[i].center_px.x - d[i].radius_px >= 0);
                        CHECK(d[i].center_px.x + d[i].radius_px <= w);
                        CHECK(d[i].center_px.y - d[i].radius_px >= 0);
                        CHECK(d[i].center_px.y + d[i].radius_px <= h);
                        for (size_t j = 0; j < i; ++j)
                            CHECK(glm::length(d[i].center_px - d[j].center_px) >
                                  d[i].radius_px + d[j].radius_px);
                    }
                }
        }
    }
}
