// The error budget on a hand-written table: loading, error_at's lookup at and between grid
// points, the cheapest model within a budget per cell, and the tables it refuses.
#include <doctest/doctest.h>

#include <fstream>
#include <string>

#include "base/errors.h"
#include "studies/error_budget.h"
#include "support.h"

using namespace onlab;

namespace {

// sigma 0, 0.5, 1 by light 0, 90, 180 deg; error[s * 3 + t]. Lambert's errors are chosen so that
// each 2 x 2 block of neighbours has a different largest value (0.05, 0.20, 0.60, 0.80), so a
// lookup that takes the wrong block shows. on-full's row holds 0.5 everywhere: the reference
// itself must count as 0 whatever the file says. The models are listed out of cost order.
const char* const kTable = R"({
  "renderer": "hand-written",
  "sigmas": [0, 0.5, 1],
  "light_thetas": [0, 90, 180],
  "models": [
    {"name": "on-full", "cost_ms": 3, "error": [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]},
    {"name": "lambert", "cost_ms": 1,
     "error": [0.01, 0.02, 0.03,
               0.04, 0.05, 0.20,
               0.60, 0.07, 0.80]},
    {"name": "on-simple", "cost_ms": 2,
     "error": [0.02, 0.02, 0.02,
               0.02, 0.09, 0.02,
               0.02, 0.30, 0.30]}
  ]
})";

std::filesystem::path write(const test::TempDir& dir, const std::string& name,
                            const std::string& text)
{
    const std::filesystem::path path = dir / name;
    std::ofstream(path) << text;
    return path;
}

// The message of the UsageError that load_error_table throws, or "" if it loads.
std::string refusal(const std::filesystem::path& path)
{
    try {
        load_error_table(path);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

const ErrorTable::Entry& entry(const ErrorTable& t, const std::string& name)
{
    for (const ErrorTable::Entry& e : t.models)
        if (e.model.name() == name)
            return e;
    FAIL("no entry " << name);
    return t.models.front(); // not reached: FAIL throws
}

// Two rows of the grid at sigma 0.25 and 0.75, the light 45 deg from the view (no camera orbit).
GridScene two_column_scene()
{
    GridScene scene;
    scene.rows = parse_model_list("on-full,on-full");
    scene.sigmas = {0.25, 0.75};
    scene.light_theta_deg = 45;
    return scene;
}

} // namespace

TEST_SUITE("error budget")
{
    TEST_CASE("load_error_table reads a hand-written table, cheapest first")
    {
        const test::TempDir dir("error_budget_load");
        const ErrorTable t = load_error_table(write(dir, "t.json", kTable));
        CHECK(t.renderer == "hand-written");
        CHECK(t.sigmas == std::vector<double>{0, 0.5, 1});
        CHECK(t.light_thetas == std::vector<double>{0, 90, 180});
        REQUIRE(t.models.size() == 3);
        // Sorted by cost, whatever the file's order: apply_error_budget takes the first that fits.
        CHECK(t.models[0].model.name() == "lambert");
        CHECK(t.models[1].model.name() == "on-simple");
        CHECK(t.models[2].model.name() == "on-full");
        CHECK(t.models[0].cost_ms == 1);
        CHECK(t.models[0].error[5] == 0.20); // sigma 0.5, light 180
    }

    TEST_CASE("error_at: the largest of the four grid values around the point")
    {
        const test::TempDir dir("error_budget_lookup");
        const ErrorTable t = load_error_table(write(dir, "t.json", kTable));
        const ErrorTable::Entry& lambert = entry(t, "lambert");
        // Between grid points: the block the point lies in.
        CHECK(t.error_at(lambert, 0.25, 45) == 0.05);  // max(0.01, 0.02, 0.04, 0.05)
        CHECK(t.error_at(lambert, 0.25, 135) == 0.20); // max(0.02, 0.03, 0.05, 0.20)
        CHECK(t.error_at(lambert, 0.75, 45) == 0.60);  // max(0.04, 0.05, 0.60, 0.07)
        CHECK(t.error_at(lambert, 0.75, 135) == 0.80); // max(0.05, 0.20, 0.07, 0.80)
        // At a grid point, the block towards larger sigma and theta: the measured 0.01 at (0, 0)
        // is not promised, nor 0.05 at (0.5, 90).
        CHECK(t.error_at(lambert, 0, 0) == 0.05);
        CHECK(t.error_at(lambert, 0.5, 90) == 0.80);
        CHECK(t.error_at(lambert, 0.4999, 89.99) == 0.05); // just below it: the block before
        // On the last sigma, the edge's two values; at the last corner, its one value.
        CHECK(t.error_at(lambert, 1, 0) == 0.60); // max(0.60, 0.07)
        CHECK(t.error_at(lambert, 1, 180) == 0.80);
        // Beyond the grid: the edge (sigma 10 is read as sigma 1, -1 deg as 0 deg).
        CHECK(t.error_at(lambert, 10, 170) == 0.80); // max(0.07, 0.80)
        CHECK(t.error_at(lambert, 10, 10) == 0.60);
        CHECK(t.error_at(lambert, 0.25, -1) == 0.05);
        const ErrorTable::Entry& simple = entry(t, "on-simple");
        CHECK(t.error_at(simple, 0.25, 45) == 0.09);
        CHECK(t.error_at(simple, 0.75, 45) == 0.30);
    }

    TEST_CASE("apply_error_budget: per cell the cheapest model within the budget")
    {
        const test::TempDir dir("error_budget_apply");
        const ErrorTable t = load_error_table(write(dir, "t.json", kTable));
        const auto choice = [&](double budget) {
            GridScene scene = two_column_scene();
            FreeSphere sphere{{0.5, 0.5}, 0.1, parse_model("on-full"), 0.75, {0.8, 0.8, 0.8}, ""};
            scene.spheres.push_back(sphere);
            apply_error_budget(scene, t, budget, "t.json");
            REQUIRE(scene.cell_models.size() == 4); // every cell of both rows
            for (int r = 0; r < 2; ++r)             // a cell's choice depends on its sigma only
                for (int c = 0; c < 2; ++c)
                    CHECK(scene.cell_models.at({r, c}).model == scene.cell_models.at({0, c}).model);
            return scene;
        };
        // Light 45 deg: sigma 0.25 looks in lambert's block 0.05, sigma 0.75 in 0.60 (on-simple's:
        // 0.09 and 0.30).
        GridScene s = choice(0.1);
        CHECK(s.cell_models.at({0, 0}).model.name() == "lambert");
        CHECK(s.cell_models.at({0, 1}).model.name() == "on-full"); // 0.60 and 0.30 are over 0.1
        CHECK(s.cell_models.at({0, 0}).why.find("measured max error 0.05 at sigma 0.25, light "
                                                "45 deg; 1.00 ms; t.json") != std::string::npos);
        // on-full is the reference: error 0, though its row in the file says 0.5.
        CHECK(s.cell_models.at({0, 1}).why.find("measured max error 0 at") != std::string::npos);
        CHECK(s.spheres[0].model.name() == "on-full");

        s = choice(0.3); // the budget is inclusive: on-simple's 0.30 fits
        CHECK(s.cell_models.at({0, 0}).model.name() == "lambert");
        CHECK(s.cell_models.at({0, 1}).model.name() == "on-simple");
        CHECK(s.spheres[0].model.name() == "on-simple");
        CHECK(s.spheres[0].why.find("measured max error 0.3 at sigma 0.75") != std::string::npos);

        s = choice(0.6); // now lambert fits both, and it is the cheapest
        CHECK(s.cell_models.at({0, 1}).model.name() == "lambert");
        CHECK(s.spheres[0].model.name() == "lambert");

        s = choice(0.04); // below lambert's 0.05 and on-simple's 0.09: the reference everywhere
        CHECK(s.cell_models.at({0, 0}).model.name() == "on-full");
    }

    TEST_CASE("a budget no listed model meets: on-full, saying nothing cheaper qualifies")
    {
        const test::TempDir dir("error_budget_none");
        // No on-full row: nothing in the table meets 0.01 at sigma 0.75.
        const ErrorTable t = load_error_table(write(dir, "t.json", R"({
          "renderer": "hand-written", "sigmas": [0, 1], "light_thetas": [0, 180],
          "models": [{"name": "lambert", "cost_ms": 1, "error": [0.5, 0.5, 0.5, 0.5]}]})"));
        GridScene scene = two_column_scene();
        apply_error_budget(scene, t, 0.01, "t.json");
        for (int c = 0; c < 2; ++c) {
            CHECK(scene.cell_models.at({0, c}).model.name() == "on-full");
            CHECK(scene.cell_models.at({0, c}).why.find("nothing cheaper qualifies") !=
                  std::string::npos);
        }
        apply_error_budget(scene, t, 0.5, "t.json"); // exactly its error: lambert fits
        CHECK(scene.cell_models.at({0, 1}).model.name() == "lambert");
    }

    TEST_CASE("bad tables are refused, naming the file")
    {
        const test::TempDir dir("error_budget_bad");
        const std::filesystem::path missing = dir / "missing.json";
        CHECK(refusal(missing).find("cannot read the error table '" + missing.string()) !=
              std::string::npos);
        CHECK(refusal(missing).find("onlab bench --error-table") != std::string::npos);

        const std::string grid = R"("renderer": "r", "sigmas": [0, 1], "light_thetas": [0, 180])";
        const std::string lambert = R"({"name": "lambert", "cost_ms": 1, "error": [0, 0, 0, 0]})";
        const std::pair<const char*, std::string> bad[] = {
            {"not JSON", "{ sigmas: "},
            {"no models", "{" + grid + "}"},
            {"no renderer",
             R"({"sigmas": [0, 1], "light_thetas": [0, 180], "models": [)" + lambert + "]}"},
            {"no models listed", "{" + grid + R"(, "models": []})"},
            {"empty grid", R"({"renderer": "r", "sigmas": [], "light_thetas": [0, 180],
                               "models": [{"name": "lambert", "cost_ms": 1, "error": []}]})"},
            {"error list too short",
             "{" + grid +
                 R"(, "models": [{"name": "lambert", "cost_ms": 1, "error": [0, 0, 0]}]})"},
            {"unknown model",
             "{" + grid +
                 R"(, "models": [{"name": "nope", "cost_ms": 1, "error": [0, 0, 0, 0]}]})"},
            {"error not a number",
             "{" + grid +
                 R"(, "models": [{"name": "lambert", "cost_ms": 1, "error": [0, 0, "x", 0]}]})"},
            {"sigmas descending", R"({"renderer": "r", "sigmas": [1, 0], "light_thetas": [0, 180],
                                      "models": [)" +
                                      lambert + "]}"},
            {"light angle repeated", R"({"renderer": "r", "sigmas": [0, 1],
                                         "light_thetas": [90, 90], "models": [)" +
                                         lambert + "]}"},
        };
        for (const auto& [what, text] : bad) {
            CAPTURE(what);
            const std::filesystem::path path = write(dir, "bad.json", text);
            const std::string message = refusal(path);
            CHECK(message.find(path.string() + ": not an error table: ") == 0);
        }
        // The sizes' message names the model; the grids' names the grid.
        CHECK(refusal(write(dir, "size.json",
                            "{" + grid +
                                R"(, "models": [{"name": "on-simple", "cost_ms": 1,
                                                 "error": [0]}]})"))
                  .find("the error list of on-simple has the wrong size") != std::string::npos);
        CHECK(refusal(write(dir, "order.json",
                            R"({"renderer": "r", "sigmas": [0, 1], "light_thetas": [180, 0],
                                "models": [)" +
                                lambert + "]}"))
                  .find("light_thetas not strictly ascending") != std::string::npos);
        // ... and a good one next to them loads.
        CHECK(refusal(write(dir, "good.json", "{" + grid + R"(, "models": [)" + lambert + "]}")) ==
              "");
    }
}
