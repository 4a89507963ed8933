// The frame's plan (scene/frame_plan.h): one layout, and every reader's part of it the same as
// the scene layer's separate answers (scene_draws, grid_cells, difference_stats, fit_labels) that
// it replaces; the runs a program each draws, and the tables the product's shaders sample.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "brdf/models.h"
#include "lut/full_lut.h"
#include "scene/difference_stats.h"
#include "scene/frame_plan.h"
#include "scene/label_layout.h"
#include "scene/layout.h"

using namespace onlab;

namespace {

GridScene three_rows()
{
    GridScene s;
    s.rows = parse_model_list("lambert,on-simple+lut,on-full+lut");
    s.sigmas = {0.0, 0.5, 1.0};
    s.cell_models[{0, 2}] = {parse_model("on-simple+lut"), "a budget's choice"};
    s.difference_rows = {2, 2};
    return s;
}

} // namespace

TEST_SUITE("scene")
{
    TEST_CASE("plan_frame: the spheres of scene_draws, in runs of one model and one view")
    {
        const GridScene scene = three_rows();
        const Frame frame{600, 400};
        const FramePlan plan = plan_frame(scene, frame, {true});
        const std::vector<SphereDraw> draws = scene_draws(scene, frame, true);
        REQUIRE(plan.spheres.size() == draws.size());
        for (size_t i = 0; i < draws.size(); ++i) {
            CAPTURE(i);
            CHECK(plan.spheres[i].model == draws[i].model);
            CHECK(plan.spheres[i].center_px == draws[i].center_px);
            CHECK(plan.spheres[i].why == draws[i].why);
        }
        // lambert x2, then the budget's on-simple+lut in row 0 joining row 1's, then row 2's
        // on-full+lut, shown as its difference.
        REQUIRE(plan.runs.size() == 3);
        CHECK(plan.runs[0].model == parse_model("lambert"));
        CHECK(plan.runs[0].count == 2);
        CHECK(plan.runs[1].model == parse_model("on-simple+lut"));
        CHECK((plan.runs[1].first == 2 && plan.runs[1].count == 4));
        CHECK(!plan.runs[1].difference);
        CHECK((plan.runs[2].first == 6 && plan.runs[2].count == 3));
        CHECK(plan.runs[2].difference);
        // The same model in and out of a difference row: two runs, two programs.
        GridScene same = scene;
        same.rows[2] = same.rows[1];
        CHECK(plan_frame(same, frame).runs.size() == 3);
    }

    TEST_CASE("plan_frame: the grid's cells where the spheres are the grid's alone, else none")
    {
        GridScene scene = three_rows();
        const Frame frame{600, 400, 100};
        const FramePlan plan = plan_frame(scene, frame);
        REQUIRE(plan.separate_cells);
        const GridCells cells = grid_cells(scene, frame);
        CHECK(plan.separate_cells->origin_px == cells.origin_px);
        CHECK(plan.separate_cells->cell_px == cells.cell_px);
        scene.spheres.push_back({{0.5, 0.5}, 0.1, Model{ModelId::lambert}, 0.3, {1, 1, 1}, ""});
        CHECK(!plan_frame(scene, frame).separate_cells);
        scene.spheres.clear();
        scene.grid = false;
        CHECK(plan_frame(scene, frame).spheres.empty());
        CHECK(!plan_frame(scene, frame).separate_cells);
    }

    TEST_CASE("the product's tables: each once, in sampler order, for the models that sample one")
    {
        const FramePlan plan = plan_frame(three_rows(), {600, 400});
        REQUIRE(plan.tables.size() == 2);
        CHECK(plan.tables[0].sampler == "u_sin_tan_lut");
        CHECK(plan.tables[0].kind == TableSpec::Kind::sin_tan);
        CHECK(plan.tables[0].mapping == LutMapping::sqrt_centred);
        CHECK(plan.tables[0].size == 512); // the scene's lut_size
        CHECK(plan.tables[0].bytes() == 512 * 512 * 4);
        CHECK(plan.tables[1].sampler == "u_full_lut");
        CHECK(plan.tables[1].size == kFullLutSize);
        CHECK(plan.tables[1].bytes() == size_t(kFullLutSize) * kFullLutSize * 16);
        const std::vector<TableSpec> chapter =
            product_tables(parse_model_list("chapter-simple+lut,lambert"), 64);
        REQUIRE(chapter.size() == 1);
        CHECK(chapter[0].mapping == LutMapping::chapter_offset);
        CHECK(chapter[0].size == 512); // the chapter's, whatever onlab's size
        CHECK(product_tables(parse_model_list("lambert,on-full,on-simple"), 512).empty());
    }

    TEST_CASE("the plan's difference rows: each once, with difference_stats's figures if asked")
    {
        GridScene scene = three_rows();
        scene.difference_reference = parse_model("lambert"); // on-full+lut's reference: on-full
        const FramePlan bare = plan_frame(scene, {600, 400});
        REQUIRE(bare.difference_rows.size() == 1);
        CHECK(bare.difference_rows[0].row == 2);
        CHECK(bare.difference_rows[0].name == "|on-full+lut - lambert|");
        CHECK(bare.difference_rows[0].stats.max == 0);
        PlanOptions options;
        options.difference_stats = true;
        const FramePlan plan = plan_frame(scene, {600, 400}, options);
        const DifferenceStats direct = difference_stats(scene, 2);
        CHECK(direct.max > 0);
        CHECK(plan.difference_rows[0].stats.max == direct.max);
        CHECK(plan.difference_rows[0].stats.rms == direct.rms);
    }

    TEST_CASE("the plan's labels are fit_labels's, fitted around the plan's own spheres")
    {
        GridScene scene = three_rows();
        scene.labels = true;
        const Frame frame{800, 450};
        // Every text n px high and half n a character wide: a font without a font file.
        const MeasureText half = [](const std::string& t, int n) {
            return TextExtent{0.5 * n * t.size(), double(n)};
        };
        const LabelFont font{half, 14, 8};
        PlanOptions options;
        options.font = &font;
        const FramePlan plan = plan_frame(scene, frame, options);
        REQUIRE(plan.labels);
        const FittedLabels direct =
            fit_labels(scene, frame, font, [&](int row) { return difference_stats(scene, row); });
        REQUIRE(plan.labels->labels.size() == direct.labels.size());
        for (size_t i = 0; i < direct.labels.size(); ++i) {
            CAPTURE(direct.labels[i].text);
            CHECK(plan.labels->labels[i].text == direct.labels[i].text);
            CHECK(plan.labels->labels[i].box.x0 == direct.labels[i].box.x0);
            CHECK(plan.labels->labels[i].box.y0 == direct.labels[i].box.y0);
        }
        REQUIRE(plan.labels->bars.size() == direct.bars.size());
        for (size_t i = 0; i < direct.bars.size(); ++i)
            CHECK(plan.labels->bars[i].saturated == direct.bars[i].saturated);
        CHECK(!plan_frame(scene, frame).labels); // no font, no labels
    }
}
