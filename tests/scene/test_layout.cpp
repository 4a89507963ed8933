// The grid's layout in pixels (scene/layout.h): equal cells that fill the image, spheres inside
// it and apart, the label bands and the window's left inset kept free, the order and materials
// of scene_draws, and the labels' positions and texts. Every expected value is worked out by hand
// from the layout's geometry, in the comments beside it. Then the labels fitted to the image
// (scene/label_layout.h) measured with the window's font: apart, inside, off the spheres at every
// size, abbreviated and dropped in turn.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "brdf/models.h"
#include "scene/label_layout.h"
#include "scene/layout.h"
#include "scene/scene.h"

using namespace onlab;

namespace {

Model model(ModelId id) { return Model{id}; }

GridScene grid_scene(std::vector<Model> rows, std::vector<double> sigmas, bool labels = false)
{
    GridScene s;
    s.rows = std::move(rows);
    s.sigmas = std::move(sigmas);
    s.labels = labels;
    return s;
}

// Every sphere within [left, right] x [bottom, top] of the image, and no two overlapping.
void check_inside_and_apart(const std::vector<SpherePlacement>& spheres, double left, double right,
                            double bottom, double top)
{
    for (size_t i = 0; i < spheres.size(); ++i) {
        const SpherePlacement& s = spheres[i];
        CAPTURE(i);
        CHECK(s.radius_px > 0);
        CHECK(s.center_px.x - s.radius_px >= left);
        CHECK(s.center_px.x + s.radius_px <= right);
        CHECK(s.center_px.y - s.radius_px >= bottom);
        CHECK(s.center_px.y + s.radius_px <= top);
        for (size_t j = i + 1; j < spheres.size(); ++j) {
            CAPTURE(j);
            const double d = std::hypot(s.center_px.x - spheres[j].center_px.x,
                                        s.center_px.y - spheres[j].center_px.y);
            CHECK(d >= s.radius_px + spheres[j].radius_px);
        }
    }
}

void check_centre(const SpherePlacement& s, int row, int column, double x, double y, double radius)
{
    CAPTURE(row);
    CAPTURE(column);
    CHECK(s.row == row);
    CHECK(s.column == column);
    CHECK(s.center_px.x == doctest::Approx(x));
    CHECK(s.center_px.y == doctest::Approx(y));
    CHECK(s.radius_px == doctest::Approx(radius));
}

} // namespace

TEST_SUITE("scene")
{
    TEST_CASE("layout_grid: equal cells that fill the image's height or width, row 0 on top")
    {
        // 1280x720, 4 rows x 6 columns: cell = min(1280/6, 720/4) = 180, so the rows fill the
        // height; the columns take 6 * 180 = 1080 of 1280, centred: x0 = 100. Centres at
        // x = 100 + (c + 0.5) 180, y = (4 - r - 0.5) 180 from the bottom; radius 0.44 * 180.
        const std::vector<SpherePlacement> s = layout_grid(4, 6, 1280, 720);
        REQUIRE(s.size() == 24);
        const double xs[] = {190, 370, 550, 730, 910, 1090}, ys[] = {630, 450, 270, 90};
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 6; ++c)
                check_centre(s[r * 6 + c], r, c, xs[c], ys[r], 79.2);
        check_inside_and_apart(s, 0, 1280, 0, 720);

        // A wide image: 1000x200, 2 x 3: cell = min(333.3, 100) = 100, the rows fill the
        // height and the columns are centred: x0 = (1000 - 300) / 2 = 350.
        const std::vector<SpherePlacement> wide = layout_grid(2, 3, 1000, 200);
        REQUIRE(wide.size() == 6);
        check_centre(wide[0], 0, 0, 400, 150, 44);
        check_centre(wide[2], 0, 2, 600, 150, 44);
        check_centre(wide[3], 1, 0, 400, 50, 44);
        check_inside_and_apart(wide, 0, 1000, 0, 200);

        // A tall one: 300x900, 2 x 3: cell = min(100, 450) = 100, the columns fill the width and
        // the rows are centred: y0 = (900 - 200) / 2 = 350, so row 0 at 350 + 150 = 500.
        const std::vector<SpherePlacement> tall = layout_grid(2, 3, 300, 900);
        REQUIRE(tall.size() == 6);
        check_centre(tall[0], 0, 0, 50, 500, 44);
        check_centre(tall[5], 1, 2, 250, 400, 44);
        check_inside_and_apart(tall, 0, 300, 0, 900);
    }

    TEST_CASE("label_bands: 14% of the width within [60, 200], 6% of the height within [18, 48]")
    {
        CHECK(label_bands(1000, 500).x == doctest::Approx(140));
        CHECK(label_bands(1000, 500).y == doctest::Approx(30));
        CHECK(label_bands(200, 100).x == doctest::Approx(60));    // 28, raised to the floor
        CHECK(label_bands(200, 100).y == doctest::Approx(18));    // 6
        CHECK(label_bands(2000, 1000).x == doctest::Approx(200)); // 280, capped
        CHECK(label_bands(2000, 1000).y == doctest::Approx(48));  // 60
    }

    TEST_CASE("layout_grid with labels keeps the left, top and bottom bands free")
    {
        // 1280x720: bands of 0.14 * 1280 = 179.2 on the left and 0.06 * 720 = 43.2 at the top
        // and at the bottom (the caption), leaving 1100.8 x 633.6; cell = min(1100.8/6,
        // 633.6/4) = 158.4; x0 = 179.2 + (1100.8 - 950.4) / 2 = 254.4, y0 = 43.2.
        const std::vector<SpherePlacement> s = layout_grid(4, 6, 1280, 720, true);
        REQUIRE(s.size() == 24);
        check_centre(s[0], 0, 0, 254.4 + 0.5 * 158.4, 43.2 + 3.5 * 158.4, 0.44 * 158.4);
        check_centre(s[23], 3, 5, 254.4 + 5.5 * 158.4, 43.2 + 0.5 * 158.4, 0.44 * 158.4);
        check_inside_and_apart(s, 179.2, 1280, 43.2, 720 - 43.2);
    }

    TEST_CASE("the Frame's left inset shifts the grid right, and at most 60% of the width")
    {
        GridScene scene = grid_scene({model(ModelId::lambert), model(ModelId::on_full),
                                      model(ModelId::on_simple), model(ModelId::eon)},
                                     {0, 0.2, 0.4, 0.6, 0.8, 1});
        // 300 px kept on the left of 1280x720: the grid lays out in 980x720, cell =
        // min(980/6, 720/4) = 163.33, the columns fill it (x0 = 300), the rows are centred:
        // y0 = (720 - 4 * 163.33) / 2 = 33.33.
        const double cell = 980.0 / 6, y0 = (720 - 4 * cell) / 2;
        const std::vector<SpherePlacement> s = layout_grid(scene, {1280, 720, 300});
        REQUIRE(s.size() == 24);
        check_centre(s[0], 0, 0, 300 + 0.5 * cell, y0 + 3.5 * cell, 0.44 * cell);
        check_centre(s[23], 3, 5, 300 + 5.5 * cell, y0 + 0.5 * cell, 0.44 * cell);
        check_inside_and_apart(s, 300, 1280, 0, 720);

        // An inset of 900 on 1000x500 is capped at 600: one row of 2 in 400x500, cell = 200,
        // centres at x = 600 + 100 and 600 + 300, y = (500 - 200) / 2 + 100.
        scene = grid_scene({model(ModelId::lambert)}, {0, 1});
        const std::vector<SpherePlacement> capped = layout_grid(scene, {1000, 500, 900});
        REQUIRE(capped.size() == 2);
        check_centre(capped[0], 0, 0, 700, 250, 88);
        check_centre(capped[1], 0, 1, 900, 250, 88);

        // The inset is kept in whole pixels: 100.7 leaves 900 px, cells of 450.
        const std::vector<SpherePlacement> whole = layout_grid(scene, {1000, 500, 100.7});
        check_centre(whole[0], 0, 0, 100 + 225, 250, 0.44 * 450);

        // With labels, the bands are those of the width left: label_bands(700, 500) = (98, 30);
        // 1 x 2 in 602 x 440 beside them and between the top and bottom bands: cell =
        // min(301, 440) = 301, x0 = 300 + 98, the row centred in the 440 between the bands.
        scene.labels = true;
        const std::vector<SpherePlacement> labelled = layout_grid(scene, {1000, 500, 300});
        check_centre(labelled[0], 0, 0, 398 + 150.5, 30 + (440 - 301) / 2.0 + 150.5, 0.44 * 301);
        check_inside_and_apart(labelled, 398, 1000, 30, 470);
    }

    TEST_CASE("scene_draws: the grid's cells row by row, then the free spheres, with materials")
    {
        GridScene scene =
            grid_scene({model(ModelId::lambert), model(ModelId::on_full)}, {0.1, 0.5});
        scene.rho = {0.3, 0.4, 0.5};
        scene.difference_rows = {1};
        scene.cell_models[{1, 0}] = {model(ModelId::eon), "the error budget's choice"};
        FreeSphere free;
        free.center = {0.25, 0.1}; // of the image, y down
        free.radius = 0.2;         // of its height
        free.model = Model{ModelId::on_simple, true};
        free.sigma = 0.3;
        free.rho = {0.5, 0.6, 0.7};
        free.why = "test.json objects[1]";
        scene.spheres.push_back(free);

        // 400x200, 2 x 2: cell = min(200, 100) = 100, x0 = 100: centres at x = 150, 250 and
        // y = 150 (row 0), 50 (row 1), radius 44. The free sphere at (0.25 * 400, 0.9 * 200),
        // radius 0.2 * 200.
        const std::vector<SphereDraw> d = scene_draws(scene, {400, 200}, true);
        REQUIRE(d.size() == 5);
        const struct {
            double x, y, radius;
            ModelId model;
            double sigma;
            bool difference;
            std::string why;
        } expected[] = {
            {150, 150, 44, ModelId::lambert, 0.1, false, "the default rows row 0, sigma column 0"},
            {250, 150, 44, ModelId::lambert, 0.5, false, "the default rows row 0, sigma column 1"},
            {150, 50, 44, ModelId::eon, 0.1, true, "the error budget's choice"},
            {250, 50, 44, ModelId::on_full, 0.5, true, "the default rows row 1, sigma column 1"},
            {100, 180, 40, ModelId::on_simple, 0.3, false, "test.json objects[1]"},
        };
        for (size_t i = 0; i < d.size(); ++i) {
            CAPTURE(i);
            CHECK(d[i].center_px.x == doctest::Approx(expected[i].x));
            CHECK(d[i].center_px.y == doctest::Approx(expected[i].y));
            CHECK(d[i].radius_px == doctest::Approx(expected[i].radius));
            CHECK(d[i].model.id == expected[i].model);
            CHECK(d[i].sigma == expected[i].sigma);
            CHECK(d[i].difference == expected[i].difference);
            CHECK(d[i].why == expected[i].why);
        }
        for (size_t i = 0; i < 4; ++i)
            CHECK(d[i].rho == scene.rho);
        CHECK(d[4].rho == free.rho);
        CHECK(d[4].model.lut);

        // The reasons are text built per sphere: left empty unless asked for.
        for (const SphereDraw& s : scene_draws(scene, {400, 200}))
            CHECK(s.why.empty());

        // No grid, or a grid without rows: the free spheres alone.
        scene.grid = false;
        REQUIRE(scene_draws(scene, {400, 200}).size() == 1);
        scene.grid = true;
        scene.rows.clear();
        REQUIRE(scene_draws(scene, {400, 200}).size() == 1);
    }

    TEST_CASE("grid_labels: sigma with its unit above each column, the model beside each row")
    {
        GridScene scene = grid_scene(
            {model(ModelId::lambert), model(ModelId::on_full), model(ModelId::on_simple)},
            {0, 0.25, 1}, true);
        scene.difference_rows = {2};
        scene.difference_reference = model(ModelId::on_full);

        // 1000x500: bands (140, 30) and a bottom band of 30, leaving 860 x 440; cell =
        // min(286.7, 146.67) = 146.67, x0 = 140 + (860 - 440) / 2 = 350, y0 = 30. Column
        // centres 350 + (c + 0.5) 146.67; the column labels centred on them, halfway down the
        // top band (15); the row labels 6 px from the left edge, at the row's centre from the
        // top: 500 - 30 - (3 - r - 0.5) 146.67.
        const double cell = 440.0 / 3;
        const std::vector<Label> labels = grid_labels(scene, {1000, 500});
        const struct {
            std::string text;
            double x, y;
            bool centred;
        } expected[] = {
            {"sigma = 0.00 rad", 350 + 0.5 * cell, 15, true},
            {"lambert", 6, 470 - 2.5 * cell, false},
            {"sigma = 0.25 rad", 350 + 1.5 * cell, 15, true},
            {"sigma = 1.00 rad", 350 + 2.5 * cell, 15, true},
            {"on-full", 6, 470 - 1.5 * cell, false},
            {"|on-simple - on-full|", 6, 470 - 0.5 * cell, false},
        };
        REQUIRE(labels.size() == 6);
        for (size_t i = 0; i < labels.size(); ++i) {
            CAPTURE(i);
            CHECK(labels[i].text == expected[i].text);
            CHECK(labels[i].x == doctest::Approx(expected[i].x));
            CHECK(labels[i].y == doctest::Approx(expected[i].y));
            CHECK(labels[i].centred == expected[i].centred);
        }

        // With 300 px kept on the left the row labels start 6 px past it; the columns follow the
        // grid: label_bands(700, 500) = (98, 30), cell = min(602/3, 440/3) = 146.67, x0 = 300 +
        // 98 + (602 - 440) / 2 = 479.
        const std::vector<Label> inset = grid_labels(scene, {1000, 500, 300});
        REQUIRE(inset.size() == 6);
        CHECK(inset[0].x == doctest::Approx(479 + 0.5 * cell));
        CHECK(inset[0].y == doctest::Approx(15));
        CHECK(inset[1].x == doctest::Approx(306));
        CHECK(inset[1].y == doctest::Approx(470 - 2.5 * cell));
        // ... and the inset is capped at 60% of the width for the labels too.
        CHECK(grid_labels(scene, {1000, 500, 900})[1].x == doctest::Approx(606));

        // A scene without a grid has no labels.
        scene.grid = false;
        CHECK(grid_labels(scene, {1000, 500}).empty());
    }
}

namespace {

// Dear ImGui's default font, ProggyClean at 13 px, as the window measures its labels: every glyph
// 7 px wide, a line 13 px tall (ImGui::CalcTextSize; checked against ImGui 1.86).
LabelFont window_font()
{
    return {[](const std::string& text, int) {
                return TextExtent{7.0 * text.size(), 13.0};
            },
            13, 13};
}

// The window's frame at a size: the panels' column as a window of that size starts with it.
Frame window_frame(int width, int height)
{
    return {width, height, window_left_inset(window_starts_collapsed(width, height))};
}

DifferenceStats no_stats(int) { return {0.12, 0.05}; }

// The default grid with labels, two difference rows, and two free spheres: one clear of the grid
// (on the right), one over its middle.
GridScene busy_scene()
{
    GridScene scene;
    scene.labels = true;
    scene.difference_rows = {2, 3};
    FreeSphere clear{{0.93, 0.15}, 0.05, Model{ModelId::lambert}, 0.0, {0.8, 0.8, 0.8}, ""};
    FreeSphere over{{0.6, 0.5}, 0.12, Model{ModelId::on_simple}, 0.3, {0.8, 0.6, 0.4}, ""};
    scene.spheres = {clear, over};
    return scene;
}

size_t count(const FittedLabels& f, LabelKind kind)
{
    return size_t(std::count_if(f.labels.begin(), f.labels.end(),
                                [&](const FittedLabel& l) { return l.kind == kind; }));
}

} // namespace

TEST_SUITE("scene")
{
    TEST_CASE("label_problems finds labels outside the image, on each other and on spheres")
    {
        GridScene scene = grid_scene({model(ModelId::lambert)}, {0, 1}, true);
        const Frame frame{400, 200};
        FittedLabels f = fit_labels(scene, frame, window_font(), no_stats);
        REQUIRE(label_problems(f, frame).empty());
        FittedLabels moved = f;
        moved.labels[0].box.x1 = 401; // past the right edge
        REQUIRE_FALSE(label_problems(moved, frame).empty());
        CHECK(label_problems(moved, frame)[0] ==
              "'sigma = 0.00 rad': outside the image's free part");
        moved = f;
        moved.labels[1].box = moved.labels[0].box; // on the first one
        CHECK_FALSE(label_problems(moved, frame).empty());
        moved = f;
        moved.labels[0].box = moved.grid_spheres[0]; // on a sphere
        CHECK_FALSE(label_problems(moved, frame).empty());
        // The window's panels are not the image's free part.
        CHECK_FALSE(label_problems(f, {400, 200, 10}).empty()); // the row labels start at 6
    }

    TEST_CASE("the window's labels as grid_labels left them overprint at 960x540")
    {
        // The user's report: `window --size 960x540` with the panel's 400 px column. Each sigma
        // label "sigma = 0.00 rad" is 112 px wide, the columns 80 px apart.
        GridScene scene = busy_scene();
        const Frame frame{960, 540, 400};
        FittedLabels unfitted;
        unfitted.left = 400;
        for (const Label& l : grid_labels(scene, frame)) {
            const double w = 7.0 * l.text.size(), x0 = l.centred ? l.x - w / 2 : l.x;
            unfitted.labels.push_back({l.text,
                                       l.x,
                                       l.y,
                                       l.centred,
                                       13,
                                       LabelKind::column,
                                       {x0, l.y - 6.5, x0 + w, l.y + 6.5}});
        }
        CHECK_FALSE(label_problems(unfitted, frame).empty());
    }

    TEST_CASE("fitted labels keep apart, inside the image and off the spheres at every size")
    {
        for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1920, 1080},
                                                                   {1280, 720},
                                                                   {960, 540},
                                                                   {800, 450},
                                                                   {640, 360},
                                                                   {480, 270},
                                                                   {320, 180},
                                                                   {400, 800}}) {
            CAPTURE(w);
            CAPTURE(h);
            for (const Frame& frame : {window_frame(w, h), Frame{w, h}}) {
                CAPTURE(frame.left_inset_px);
                const FittedLabels f = fit_labels(busy_scene(), frame, window_font(), no_stats);
                const std::vector<std::string> problems = label_problems(f, frame);
                for (const std::string& p : problems)
                    MESSAGE(p);
                CHECK(problems.empty());
                // Every row keeps a label, if shortened; the last column always has its sigma.
                CHECK(count(f, LabelKind::row) == 4);
                CHECK(count(f, LabelKind::column) >= 1);
                CHECK(std::any_of(f.labels.begin(), f.labels.end(), [](const FittedLabel& l) {
                    return l.kind == LabelKind::column && l.text.find("1.00") != std::string::npos;
                }));
            }
        }
    }

    TEST_CASE("labels abbreviate with the unit in a header, then drop columns, as the room shrinks")
    {
        GridScene scene = busy_scene();
        // 1280x720, the panel open: columns 126 px apart hold "sigma = 0.00 rad" (112 px).
        FittedLabels f = fit_labels(scene, window_frame(1280, 720), window_font(), no_stats);
        CHECK_FALSE(f.abbreviated);
        CHECK(count(f, LabelKind::column) == 6);
        CHECK(count(f, LabelKind::header) == 0);
        CHECK(f.labels[0].text == "sigma = 0.00 rad");
        // 960x540 (the panels collapsed, 130 px): 119 px apart; 0.92 * 119 < 112, so "0.00" and
        // the header "sigma (rad)".
        f = fit_labels(scene, window_frame(960, 540), window_font(), no_stats);
        CHECK(f.abbreviated);
        CHECK(count(f, LabelKind::column) == 6);
        REQUIRE(count(f, LabelKind::header) == 1);
        CHECK(f.labels[0].text == "sigma (rad)");
        CHECK(f.labels[1].text == "0.00");
        // 320x180: every other column, counted from the last.
        f = fit_labels(scene, window_frame(320, 180), window_font(), no_stats);
        CHECK(count(f, LabelKind::column) < 6);
        CHECK(f.dropped > 0);
    }

    TEST_CASE(
        "each difference row has a colour bar under its label, with the figures and the scale")
    {
        GridScene scene = busy_scene();
        const FittedLabels f = fit_labels(scene, {1280, 720}, window_font(), [](int row) {
            return DifferenceStats{0.02 * row, 0.01};
        });
        REQUIRE(f.bars.size() == 2);
        CHECK(f.bars[0].row == 2);
        CHECK(f.bars[1].row == 3);
        CHECK_FALSE(f.bars[0].saturated); // 0.04 below the scale, 0.1
        CHECK_FALSE(f.bars[1].saturated); // 0.06
        std::vector<std::string> legend;
        for (const FittedLabel& l : f.labels)
            if (l.kind == LabelKind::legend)
                legend.push_back(l.text);
        REQUIRE(legend.size() == 4);
        CHECK(legend[0] == "0 .. 0.1 pi Lr/(rho E0)");
        CHECK(legend[1] == "max 0.04, RMS 0.01");
        // The bar under the row's label, the lines under the bar.
        for (const FittedLabel& l : f.labels)
            if (l.kind == LabelKind::row && l.text.find("|on-simple -") == 0) {
                CHECK(l.box.y1 < f.bars[0].bar.y0);
            }
        scene.difference_scale = 0.03; // now both rows exceed it: saturated, and said so
        const FittedLabels s = fit_labels(scene, {1280, 720}, window_font(), [](int row) {
            return DifferenceStats{0.02 * row, 0.01};
        });
        REQUIRE(s.bars.size() == 2);
        CHECK(s.bars[0].saturated);
        CHECK(s.bars[0].beyond.x0 > s.bars[0].bar.x1);
        CHECK(std::count_if(s.labels.begin(), s.labels.end(), [](const FittedLabel& l) {
                  return l.text.find("saturated") == 0;
              }) == 2);
        CHECK(label_problems(s, {1280, 720}).empty());
    }

    TEST_CASE("each free sphere is labelled with its model and sigma, next to it")
    {
        GridScene scene = busy_scene();
        scene.grid = false;
        const FittedLabels f = fit_labels(scene, {1280, 720}, window_font(), no_stats);
        REQUIRE(count(f, LabelKind::sphere) == 2);
        const char* expected[] = {"lambert, sigma = 0.00 rad", "on-simple, sigma = 0.30 rad"};
        size_t i = 0;
        for (const FittedLabel& l : f.labels) {
            if (l.kind != LabelKind::sphere)
                continue;
            CHECK(l.text == expected[i]);
            // Within a few pixels of its sphere's box.
            const Box& s = f.free_spheres[i];
            CHECK(boxes_meet(l.box, s, 6));
            CHECK_FALSE(boxes_meet(l.box, s));
            ++i;
        }
        CHECK(label_problems(f, {1280, 720}).empty());
        // Over the grid, the second sphere's label sits on a grid sphere, on its dark backdrop.
        scene.grid = true;
        const FittedLabels g = fit_labels(scene, {1280, 720}, window_font(), no_stats);
        CHECK(count(g, LabelKind::sphere) == 2);
        CHECK(label_problems(g, {1280, 720}).empty());
    }

    TEST_CASE("the window's panels: collapsed on a small window, a narrow column then")
    {
        CHECK_FALSE(window_starts_collapsed(1280, 720));
        CHECK(window_starts_collapsed(960, 540));
        CHECK(window_starts_collapsed(1280, 500));
        CHECK(window_left_inset(false) == 400); // the column the window always kept
        CHECK(window_left_inset(true) == 130);
    }
}
