// render/labels.h: the labels `render --labels` draws, measured with its own font (OpenImageIO's
// text extents of DejaVu Sans): apart and inside at every size, their ink inside their boxes; the
// difference rows' colour bars in the heat map's colours and their figures in the metadata,
// against an independent sum over the spheres; free spheres labelled from a scene file.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <OpenImageIO/imagebuf.h>

#include "base/numbers.h"
#include "brdf/models.h"
#include "render/heat.h"
#include "render/labels.h"
#include "scene/scene_file.h"
#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace {

// The default grid with labels and its two simplified rows as differences: what
// `render --labels --difference 2,3` draws.
GridScene labelled_difference_scene()
{
    GridScene scene;
    scene.labels = true;
    scene.difference_rows = {2, 3};
    return scene;
}

std::string attribute(const OIIO::ImageBuf& image, const std::string& name)
{
    return image.spec().get_string_attribute("onlab:" + name);
}

// |model - on-full| in pi Lr/(rho E0) over a sphere's visible disc, summed here from scratch: the
// light from its angles, the normals at the centres of a 40 x 40 grid over the disc.
void add_disc_errors(Model model, double sigma, double& max, double& sum_sq, size_t& n)
{
    const double t = 45 * kPi / 180, p = 135 * kPi / 180, rho = 0.8;
    const glm::dvec3 light(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j) {
            const double x = (i + 0.5) / 20 - 1, y = (j + 0.5) / 20 - 1;
            if (x * x + y * y >= 1)
                continue;
            const glm::dvec3 normal(x, y, std::sqrt(1 - x * x - y * y));
            const double e =
                std::abs(evaluate(model, normal, light, {0, 0, 1}, sigma, rho) -
                         evaluate(Model{ModelId::on_full}, normal, light, {0, 0, 1}, sigma, rho)) *
                kPi / rho;
            max = std::max(max, e);
            sum_sq += e * e;
            ++n;
        }
}

} // namespace

TEST_SUITE("render")
{
    TEST_CASE("render's labels keep apart, inside the image and off the spheres at every size")
    {
        GridScene scene = labelled_difference_scene();
        scene.spheres.push_back(
            {{0.6, 0.5}, 0.12, Model{ModelId::on_simple}, 0.3, {0.8, 0.6, 0.4}, ""});
        for (const auto& [w, h] : std::vector<std::pair<int, int>>{
                 {1920, 1080}, {1280, 720}, {960, 540}, {640, 360}, {480, 270}, {320, 180}}) {
            CAPTURE(w);
            CAPTURE(h);
            const FittedLabels f = render_labels(scene, w, h);
            const std::vector<std::string> problems = label_problems(f, {w, h});
            for (const std::string& p : problems)
                MESSAGE(p);
            CHECK(problems.empty());
            // The figures stay, if small, down to rows 81 px apart (at 480x270, under the
            // caption's band, 58 px, they drop: the metadata still has them).
            CHECK(f.bars.size() == (h >= 360 ? 2u : 0u));
            CHECK(std::count_if(f.labels.begin(), f.labels.end(), [](const FittedLabel& l) {
                      return l.kind == LabelKind::caption;
                  }) == 1);
            CHECK(std::count_if(f.labels.begin(), f.labels.end(), [](const FittedLabel& l) {
                      return l.kind == LabelKind::row;
                  }) == 4);
        }
        // 480x270 is the user's report: the sigma labels shorten under a header there.
        const FittedLabels small = render_labels(scene, 480, 270);
        CHECK(small.abbreviated);
        CHECK(small.labels[0].text == "sigma (rad)");
    }

    TEST_CASE("every label's ink lies inside the box it was fitted with")
    {
        // The boxes are what the fitting keeps apart: drawn on black, no ink may fall outside
        // them (one pixel of antialiasing allowed).
        for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1280, 720}, {480, 270}}) {
            CAPTURE(w);
            GridScene scene = labelled_difference_scene();
            scene.spheres.push_back({{0.9, 0.1}, 0.05, Model{ModelId::lambert}, 0, {1, 1, 1}, ""});
            Image image{w, h, std::vector<float>(size_t(w) * h * 3, 0.0f)};
            const FittedLabels f = render_labels(scene, w, h);
            draw_labels(image, f);
            std::vector<Box> boxes;
            for (const FittedLabel& l : f.labels)
                boxes.push_back(l.box);
            for (const ColourBar& c : f.bars)
                boxes.insert(boxes.end(), {c.bar, c.beyond});
            size_t ink = 0, outside = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    if (image.rgb[(size_t(y) * w + x) * 3 + 1] <= 0.02f)
                        continue;
                    ++ink;
                    const Box px{x + 0.5, y + 0.5, x + 0.5, y + 0.5};
                    if (std::none_of(boxes.begin(), boxes.end(),
                                     [&](const Box& b) { return boxes_meet(px, b, 1.0); }))
                        ++outside;
                }
            CHECK(ink > 1000);
            CHECK(outside == 0);
        }
    }

    TEST_CASE("render --difference: the figures in the metadata, against the spheres summed afresh")
    {
        const test::TempDir dir("difference_figures");
        for (const char* name : {"d.exr", "d.png"}) {
            CAPTURE(name);
            const test::RunResult r =
                test::run_onlab({"render", "--difference", "2,3", "--labels", "--size", "640x360",
                                 "--out", (dir / name).string()});
            REQUIRE_MESSAGE(r.exit_code == 0, r.err);
            OIIO::ImageBuf image((dir / name).string());
            REQUIRE(image.read());
            CHECK(attribute(image, "difference_scale").rfind("0.1 (pi Lr/(rho E0)", 0) == 0);
            // Row 3 is on-simple+lut: its double reference is on-simple's, the function its
            // table approximates.
            for (int row : {2, 3}) {
                CAPTURE(row);
                double max = 0, sum_sq = 0;
                size_t n = 0;
                for (double sigma : {0.0, 0.2, 0.4, 0.6, 0.8, 1.0})
                    add_disc_errors(Model{ModelId::on_simple}, sigma, max, sum_sq, n);
                const std::string key = "difference_row" + std::to_string(row);
                CHECK(std::stod(attribute(image, key + "_max")) ==
                      doctest::Approx(max).epsilon(1e-5));
                CHECK(std::stod(attribute(image, key + "_rms")) ==
                      doctest::Approx(std::sqrt(sum_sq / n)).epsilon(1e-5));
                CHECK(max > 0.1); // beyond the heat map's top, and said so
                CHECK(attribute(image, key + "_saturated").rfind("yes", 0) == 0);
                CHECK(attribute(image, key).find("|on-simple") == 0);
            }
            CHECK(attribute(image, "difference_row1_max").empty());
        }
    }

    TEST_CASE("render --difference --labels draws each row's colour bar in the heat map's colours")
    {
        const test::TempDir dir("colour_bar");
        const test::RunResult r =
            test::run_onlab({"render", "--difference", "2,3", "--labels", "--size", "960x540",
                             "--out", (dir / "d.exr").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        OIIO::ImageBuf image((dir / "d.exr").string());
        REQUIRE(image.read());
        const FittedLabels f = render_labels(labelled_difference_scene(), 960, 540);
        REQUIRE(f.bars.size() == 2);
        float px[3];
        for (const ColourBar& c : f.bars) {
            CAPTURE(c.row);
            const int x0 = int(std::lround(c.bar.x0)), x1 = int(std::lround(c.bar.x1));
            const int y = int(0.5 * (c.bar.y0 + c.bar.y1));
            REQUIRE(x1 - x0 > 40);
            for (int x = x0; x < x1; ++x) {
                const glm::vec3 expected = heat(float((x - x0 + 0.5) / (x1 - x0)));
                image.getpixel(x, y, px);
                CAPTURE(x);
                CHECK(px[0] == doctest::Approx(expected.x).epsilon(1e-6));
                CHECK(px[1] == doctest::Approx(expected.y).epsilon(1e-6));
                CHECK(px[2] == doctest::Approx(expected.z).epsilon(1e-6));
            }
            // The saturation marker past the top: the top's colour, white.
            REQUIRE(c.saturated);
            image.getpixel(int(c.beyond.x0) + 1, int(0.5 * (c.beyond.y0 + c.beyond.y1)), px);
            CHECK(px[1] == doctest::Approx(1.0f));
        }
        // The bar's colours are the shader's: the pixel at the centre of the sigma = 1 sphere of
        // row 2 shows heat(|on-simple - on-full| / 0.1) at that pixel's normal.
        const GridScene scene = labelled_difference_scene();
        const SpherePlacement s =
            layout_grid(scene, {960, 540})[2 * 6 + 5]; // a copy: the vector is a temporary
        const int x = int(s.center_px.x), y_up = int(s.center_px.y); // y from the bottom
        const double nx = (x + 0.5 - s.center_px.x) / s.radius_px,
                     ny = (y_up + 0.5 - s.center_px.y) / s.radius_px;
        const glm::dvec3 n(nx, ny, std::sqrt(1 - nx * nx - ny * ny)), v(0, 0, 1);
        const glm::dvec3 l = grid_light_direction(scene);
        const double e = std::abs(evaluate(Model{ModelId::on_simple}, n, l, v, 1.0, 0.8) -
                                  evaluate(Model{ModelId::on_full}, n, l, v, 1.0, 0.8)) *
                         kPi / 0.8;
        image.getpixel(x, 540 - 1 - y_up, px);
        const glm::vec3 expected = heat(float(e / 0.1));
        CHECK(px[0] == doctest::Approx(expected.x).epsilon(1e-3));
        CHECK(px[1] == doctest::Approx(expected.y).epsilon(1e-3));
        CHECK(px[2] == doctest::Approx(expected.z).epsilon(1e-3));
    }

    TEST_CASE("a scene file's free spheres are labelled with their model and sigma")
    {
        const test::TempDir dir("free_labels");
        std::ofstream(dir / "s.json") << R"({"labels": true, "objects": [
            {"type": "grid", "rows": ["lambert", "on-full"], "sigmas": [0, 0.5, 1.0]},
            {"type": "sphere", "center": [0.5, 0.5], "radius": 0.2,
             "material": {"model": "on-simple", "sigma": 0.3, "rho": [0.8, 0.6, 0.4]}},
            {"type": "sphere", "center": [0.92, 0.85], "radius": 0.06,
             "material": {"model": "lambert", "rho": 0.5}}]})";
        const test::RunResult r =
            test::run_onlab({"render", "--scene", (dir / "s.json").string(), "--size", "640x360",
                             "--out", (dir / "s.exr").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        OIIO::ImageBuf image((dir / "s.exr").string());
        REQUIRE(image.read());
        const FittedLabels f = render_labels(load_scene(dir / "s.json"), 640, 360);
        std::vector<FittedLabel> spheres;
        for (const FittedLabel& l : f.labels)
            if (l.kind == LabelKind::sphere)
                spheres.push_back(l);
        REQUIRE(spheres.size() == 2);
        CHECK(spheres[0].text == "on-simple, sigma = 0.30 rad");
        CHECK(spheres[1].text == "lambert, sigma = 0.00 rad");
        CHECK(label_problems(f, {640, 360}).empty());
        for (size_t i = 0; i < 2; ++i) {
            CAPTURE(i);
            const Box& b = spheres[i].box;
            CHECK(boxes_meet(b, f.free_spheres[i], 6)); // next to its sphere
            // ... and drawn: white ink inside its box.
            int ink = 0;
            float px[3];
            for (int y = int(b.y0); y < int(b.y1); ++y)
                for (int x = int(b.x0); x < int(b.x1); ++x) {
                    image.getpixel(x, y, px);
                    ink += px[0] > 0.9f && px[2] > 0.9f;
                }
            CHECK(ink > 20);
        }
    }
}
