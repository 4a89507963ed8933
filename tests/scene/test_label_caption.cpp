// The caption under the grid (scene/label_caption.cpp) and the columns in r: what a reader needs
// to know that no row or column says.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "scene/label_fitter.h"
#include "scene/label_layout.h"

using namespace onlab;

namespace {

// A font of fixed advance, as the window's: 7 px a glyph, 13 px a line.
LabelFont fixed_font()
{
    return {[](const std::string& text, int size) {
                return TextExtent{0.55 * size * text.size(), double(size)};
            },
            16, 8};
}

const FittedLabel* find_kind(const FittedLabels& f, LabelKind kind)
{
    const auto it = std::find_if(f.labels.begin(), f.labels.end(),
                                 [&](const FittedLabel& l) { return l.kind == kind; });
    return it == f.labels.end() ? nullptr : &*it;
}

} // namespace

TEST_SUITE("scene")
{
    TEST_CASE("the light's direction in words: the side it comes from, and the angles")
    {
        using onlab::detail::light_descriptions;
        CHECK(light_descriptions(45, 135).front() ==
              "light 45 deg from the view axis, from the upper left (azimuth 135 deg)");
        CHECK(light_descriptions(80, 180).front() ==
              "light 80 deg from the view axis, from the left (azimuth 180 deg)");
        CHECK(light_descriptions(30, -90).front() ==
              "light 30 deg from the view axis, from the bottom (azimuth -90 deg)");
        CHECK(light_descriptions(30, 350).front().find("from the right") != std::string::npos);
        CHECK(light_descriptions(120, 0).front().find("behind the spheres") != std::string::npos);
        CHECK(light_descriptions(0, 77).front() ==
              "light along the view axis (from behind the viewer)");
        CHECK(light_descriptions(45, 135).back() == "light 45, 135 deg");
    }

    TEST_CASE("the caption sits under the grid, in the bottom band, clear of the spheres")
    {
        GridScene scene;
        scene.labels = true;
        scene.caption = "frame 2/3: light theta = 40 deg;";
        for (const auto& [w, h] : {std::pair<int, int>{1280, 720}, {640, 360}, {320, 180}}) {
            CAPTURE(w);
            const FittedLabels f = fit_labels(scene, {w, h}, fixed_font(), {});
            CHECK(label_problems(f, {w, h}).empty());
            const FittedLabel* c = find_kind(f, LabelKind::caption);
            REQUIRE(c != nullptr);
            CHECK(c->text.rfind(scene.caption, 0) == 0); // the sweep's frame first
            CHECK(c->box.y0 >= h - label_bands(w, h).y - 1);
        }
        // With the full form too long for the width, a shorter one is used, not dropped.
        const FittedLabels narrow = fit_labels(scene, {320, 180}, fixed_font(), {});
        REQUIRE(find_kind(narrow, LabelKind::caption) != nullptr);
        CHECK(find_kind(narrow, LabelKind::caption)->text.find("upper left") == std::string::npos);
    }

    TEST_CASE("columns given in r are labelled in r, under an r header when abbreviated")
    {
        GridScene scene;
        scene.labels = true;
        scene.sigmas = {sigma_of_fon_r(0.25), sigma_of_fon_r(0.5)};
        scene.roughness_unit = RoughnessUnit::r;
        const FittedLabels wide = fit_labels(scene, {1280, 720}, fixed_font(), {});
        const FittedLabel* col = find_kind(wide, LabelKind::column);
        REQUIRE(col != nullptr);
        CHECK(col->text == "r = 0.25");
        scene.sigmas.assign(12, sigma_of_fon_r(0.5));
        const FittedLabels tight = fit_labels(scene, {640, 360}, fixed_font(), {});
        REQUIRE(tight.abbreviated);
        REQUIRE(find_kind(tight, LabelKind::header) != nullptr);
        CHECK(find_kind(tight, LabelKind::header)->text == "r (0..1)");
        CHECK(find_kind(tight, LabelKind::column)->text == "0.50");
    }
}
