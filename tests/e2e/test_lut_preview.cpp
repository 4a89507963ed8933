// `onlab lut --preview`: a PNG of the size its help states, whose metadata states the tone map,
// and whose texels show the colours that tone map gives their values (the heat map and the blue
// map re-derived here from their stated stops, sRGB-encoded as a PNG holds them).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace {

struct Rgb {
    double r, g, b;
};

Rgb mix(const Rgb& a, const Rgb& b, double t)
{
    return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

// glsl/heat.glsl's stops at 0, 1/4, 1/2, 3/4, 1.
Rgb heat(double t)
{
    const Rgb c[] = {{0, 0, 0}, {0.12, 0, 0.25}, {0.75, 0.02, 0.05}, {1, 0.6, 0}, {1, 1, 1}};
    t = std::clamp(t, 0.0, 1.0);
    const int i = std::min(3, int(t * 4));
    return mix(c[i], c[i + 1], t * 4 - i);
}

// The blue map's stops as the metadata states them, at 0, 1/3, 2/3, 1.
Rgb cool(double t)
{
    const Rgb c[] = {{0, 0, 0}, {0, 0.05, 0.3}, {0.05, 0.35, 0.8}, {0.6, 0.85, 1}};
    t = std::clamp(t, 0.0, 1.0);
    const int i = std::min(2, int(t * 3));
    return mix(c[i], c[i + 1], t * 3 - i);
}

double srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055; }

std::string attribute(const OIIO::ImageBuf& image, const std::string& name)
{
    return image.spec().get_string_attribute("onlab:" + name);
}

// The preview's pixel showing texel (x, y) of a size^2 table, from the plot's place in the
// metadata ("left top width height ...").
void check_texel_colour(const OIIO::ImageBuf& preview, const OIIO::ImageBuf& table, int x, int y)
{
    std::istringstream plot(attribute(preview, "preview_plot"));
    int left = 0, top = 0, width = 0, height = 0;
    plot >> left >> top >> width >> height;
    REQUIRE(width == 512);
    const int size = table.spec().width;
    float v = 0;
    table.getpixel(x, y, &v, 1);
    const double s = std::copysign(std::log10(1 + std::abs(v)), v);
    const double s_max = std::stod(attribute(preview, "preview_s_max"));
    const double s_min = std::stod(attribute(preview, "preview_s_min"));
    const Rgb expected = s >= 0 ? heat(s / s_max) : cool(s / s_min);
    float px[3];
    // The first pixel of the texel's square (a texel at least a pixel wide), its centre inside.
    preview.getpixel(left + (x * width + size - 1) / size, top + (y * height + size - 1) / size,
                     px);
    CAPTURE(x);
    CAPTURE(y);
    CAPTURE(v);
    CHECK(std::abs(px[0] - srgb(expected.r)) <= 1.5 / 255);
    CHECK(std::abs(px[1] - srgb(expected.g)) <= 1.5 / 255);
    CHECK(std::abs(px[2] - srgb(expected.b)) <= 1.5 / 255);
}

} // namespace

TEST_SUITE("e2e")
{
    TEST_CASE("lut --preview writes a PNG of the stated size that states its tone map")
    {
        const test::TempDir dir("lut_preview");
        const test::RunResult r = test::run_onlab(
            {"lut", "--out", (dir / "o.exr").string(), "--preview", (dir / "o.png").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        REQUIRE(fs::exists(dir / "o.png"));
        std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open((dir / "o.png").string());
        REQUIRE(in);
        CHECK(std::string(in->format_name()) == "png");
        // The size --help states.
        const test::RunResult help = test::run_onlab({"lut", "--help"});
        CHECK(help.out.find("740x640") != std::string::npos);
        CHECK(in->spec().width == 740);
        CHECK(in->spec().height == 640);
        in->close();

        OIIO::ImageBuf preview((dir / "o.png").string()), table((dir / "o.exr").string());
        REQUIRE(preview.read());
        REQUIRE(table.read());
        CHECK(attribute(preview, "preview_tone_map").find("s = sign(v) log10(1 + |v|)") == 0);
        CHECK(attribute(preview, "axes") == "x = N.V, y = N.L (row 0 = first texel row)");
        // onlab's table runs from 0 to about 511 (at its corner): s_max = log10(1 + max).
        float v = 0, max = 0;
        for (int y = 0; y < 512; ++y)
            for (int x = 0; x < 512; ++x) {
                table.getpixel(x, y, &v, 1);
                max = std::max(max, v);
            }
        CHECK(max == doctest::Approx(511).epsilon(0.01));
        CHECK(std::stod(attribute(preview, "preview_s_max")) ==
              doctest::Approx(std::log10(1.0 + max)).epsilon(1e-6));
        CHECK(std::stod(attribute(preview, "preview_s_min")) == 0);
        for (const auto& [x, y] : std::vector<std::pair<int, int>>{
                 {0, 0}, {300, 200}, {511, 511}, {511, 400}, {100, 500}})
            check_texel_colour(preview, table, x, y);
    }

    TEST_CASE("lut --chapter --preview shows the negative values in the blue map")
    {
        const test::TempDir dir("lut_preview_chapter");
        const test::RunResult r =
            test::run_onlab({"lut", "--chapter", "--out", (dir / "c.exr").string(), "--preview",
                             (dir / "c.png").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        OIIO::ImageBuf preview((dir / "c.png").string()), table((dir / "c.exr").string());
        REQUIRE(preview.read());
        REQUIRE(table.read());
        CHECK(std::stod(attribute(preview, "preview_s_min")) < -7); // -2.3e7 at (256, 256)
        // (384, 384): both cosines 0.5, sin(60) tan(60) = 1.5; (256, 256) the singular texel;
        // (100, 100): both negative cosines, a negative value.
        for (const auto& [x, y] :
             std::vector<std::pair<int, int>>{{384, 384}, {256, 256}, {100, 100}, {0, 511}})
            check_texel_colour(preview, table, x, y);
    }

    TEST_CASE("lut --preview must be a writable .png, checked before the table is made")
    {
        const test::TempDir dir("lut_preview_bad");
        const test::RunResult exr = test::run_onlab(
            {"lut", "--out", (dir / "o.exr").string(), "--preview", (dir / "p.exr").string()});
        CHECK(exr.exit_code == 2);
        CHECK(exr.err.find("--preview") != std::string::npos);
        const test::RunResult missing = test::run_onlab(
            {"lut", "--out", (dir / "o.exr").string(), "--preview", "/nonexistent/p.png"});
        CHECK(missing.exit_code == 2);
        CHECK_FALSE(fs::exists(dir / "o.exr"));
    }
}
