// onlab check's picture (--image): the grid laid out as `render` lays out a labelled grid, its
// spheres against values computed here at each pixel's normal (the user's GLSL through the GL
// evaluator, the closest model through the C++ double reference), the difference row's figures
// against a sum over its discs done here, and its labels fitted with no problem.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "base/format.h"
#include "base/numbers.h"
#include "brdf/models.h"
#include "platform/headless.h"
#include "render/eval_gl.h"
#include "scene/label_layout.h"
#include "scene/layout.h"
#include "studies/check_image.h"
#include "support.h"

using namespace onlab;

namespace {

// A pixel inside a sphere and eval's point there (n = +z), in a tangent frame of its own (not
// check_image's: the models are isotropic, so any frame gives the same value).
struct DiscPixel {
    size_t index; // y * width + x
    int row;
    EvalPoint point;
    glm::dvec3 n, l, v; // in the camera frame, for the C++ reference
};

std::vector<DiscPixel> disc_pixels(const GridScene& scene, const Frame& frame)
{
    // 45 deg from the view axis, 135 deg about it: from the upper left.
    const double t = kPi / 4, p = 3 * kPi / 4;
    const glm::dvec3 l(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)),
        v(0, 0, 1);
    std::vector<DiscPixel> out;
    for (const SpherePlacement& s : layout_grid(int(scene.rows.size()), int(scene.sigmas.size()),
                                                frame.width, frame.height, true))
        for (int y = 0; y < frame.height; ++y)
            for (int x = 0; x < frame.width; ++x) {
                const double dx = (x + 0.5 - s.center_px.x) / s.radius_px,
                             dy = (frame.height - y - 0.5 - s.center_px.y) / s.radius_px;
                if (dx * dx + dy * dy >= 1)
                    continue;
                const glm::dvec3 n(dx, dy, std::sqrt(1 - dx * dx - dy * dy));
                const glm::dvec3 up =
                    std::abs(n.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
                const glm::dvec3 tx = glm::normalize(up - n * glm::dot(n, up)),
                                 ty = glm::cross(n, tx);
                const auto local = [&](const glm::dvec3& d) {
                    return glm::dvec3(glm::dot(d, tx), glm::dot(d, ty), glm::dot(d, n));
                };
                out.push_back({size_t(y) * frame.width + x,
                               s.row,
                               {local(l), local(v), scene.sigmas[s.column], 0.8},
                               n,
                               l,
                               v});
            }
    return out;
}

const FittedLabel* label_of(const FittedLabels& f, LabelKind kind, const std::string& part)
{
    for (const FittedLabel& l : f.labels)
        if (l.kind == kind && l.text.find(part) != std::string::npos)
            return &l;
    return nullptr;
}

} // namespace

TEST_SUITE("check")
{
    TEST_CASE("check's image: the user row is pi times its GLSL, the difference row's figures "
              "are its discs', the labels fit")
    {
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        const Model shader = parse_model(
            "file:" + (test::source_dir() / "tests/data/user/flawed/no_inv_pi.glsl").string());
        const Model closest{ModelId::on_simple};
        const CheckPicture pic = check_picture(library, shader, closest, {});
        REQUIRE(pic.image.width == kCheckWidth);
        REQUIRE(pic.image.height > kCheckGridHeight); // the plot below
        CHECK(pic.grid.width == kCheckWidth);
        CHECK(pic.grid.height == kCheckGridHeight);

        // The spheres where render's labelled layout puts them, each pixel at its own normal.
        const std::vector<DiscPixel> pixels = disc_pixels(pic.scene, pic.grid);
        std::vector<EvalPoint> points;
        for (const DiscPixel& p : pixels)
            points.push_back(p.point);
        const GlEvaluator evaluator(library, {shader}, {});
        const std::vector<float> user = evaluator.evaluate(points).front();
        double max = 0, sum_sq = 0;
        size_t count = 0, user_off = 0, closest_off = 0;
        for (size_t i = 0; i < pixels.size(); ++i) {
            const DiscPixel& p = pixels[i];
            const float shown = pic.image.rgb[p.index * 3 + 1]; // green: rho's channel
            const double reference = evaluate(closest, p.n, p.l, p.v, p.point.sigma, 0.8);
            if (p.row == 0 && std::abs(shown - kPi * user[i]) > 1e-5 * (1 + kPi * user[i]))
                ++user_off;
            if (p.row == 1 && std::abs(shown - kPi * reference) > 1e-4)
                ++closest_off;
            if (p.row == 2) {
                // |shader - closest| in pi Lr/(rho E0), the user's GLSL against the reference.
                const double e = kPi * std::abs(user[i] - reference) / 0.8;
                max = std::max(max, e);
                sum_sq += e * e;
                ++count;
            }
        }
        CHECK(user_off == 0);
        CHECK(closest_off == 0);
        REQUIRE(count > 0);
        const double rms = std::sqrt(sum_sq / count);
        // no_inv_pi is pi times on-simple: (pi - 1) on-simple's value off, far past the scale.
        CHECK(max > kCheckHeatTop);
        CHECK(pic.difference.max == doctest::Approx(max).epsilon(1e-4));
        CHECK(pic.difference.rms == doctest::Approx(rms).epsilon(1e-4));

        // The labels as render fits them, with nothing dropped, outside or overlapping.
        const std::vector<std::string> problems = label_problems(pic.labels, pic.grid);
        for (const std::string& p : problems)
            MESSAGE(p);
        CHECK(problems.empty());
        CHECK(pic.labels.dropped == 0);
        CHECK(label_of(pic.labels, LabelKind::row, "no_inv_pi.glsl"));
        CHECK(label_of(pic.labels, LabelKind::row, "no_inv_pi.glsl - on-simple"));
        const FittedLabel* on_simple = label_of(pic.labels, LabelKind::row, "on-simple");
        CHECK(on_simple);
        int columns = 0;
        for (const FittedLabel& l : pic.labels.labels)
            columns += l.kind == LabelKind::column;
        CHECK(columns == 6);
        CHECK(label_of(pic.labels, pic.labels.abbreviated ? LabelKind::header : LabelKind::column,
                       "rad"));
        const FittedLabel* caption = label_of(pic.labels, LabelKind::caption, "light 45");
        REQUIRE(caption);
        REQUIRE(pic.labels.bars.size() == 1);
        CHECK(pic.labels.bars[0].row == kCheckDifferenceRow);
        CHECK(pic.labels.bars[0].saturated);
        CHECK(label_of(pic.labels, LabelKind::legend,
                       "max " + format_text("%.3g", pic.difference.max)));
        CHECK(label_of(pic.labels, LabelKind::legend,
                       "RMS " + format_text("%.3g", pic.difference.rms)));
        // Drawn: white ink inside the caption's box, on the grey background.
        float brightest = 0;
        for (int y = int(caption->box.y0); y < int(caption->box.y1); ++y)
            for (int x = int(caption->box.x0); x < int(caption->box.x1); ++x)
                brightest = std::max(brightest, pic.image.rgb[(size_t(y) * kCheckWidth + x) * 3]);
        CHECK(brightest > 0.5f);
    }
}
