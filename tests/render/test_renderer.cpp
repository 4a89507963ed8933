// The renderer end to end: radiometry against the C++ reference, the committed screenshots at
// OpenImageIO's test thresholds, determinism, and the LUT built only when a row needs it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "base/numbers.h"
#include "brdf/models.h"
#include "lut/full_lut.h"
#include "platform/headless.h"
#include "render/renderer.h"
#include "render/sphere_mesh.h"
#include "scene/layout.h"
#include "scene/scene.h"
#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace {

struct Shot {
    std::string name;
    std::vector<std::string> args;
};

// The images a manifest lists (screenshots/ for the README, docs/lesson/ for the lesson): a file
// name, then the arguments of `onlab render` that make it, or of another subcommand named first
// (`plot ...`, or `lut ...` for its --preview).
std::vector<Shot> manifest(const fs::path& dir)
{
    std::vector<Shot> shots;
    for (const std::string& line : test::lines_of(test::read_file(dir / "manifest.txt"))) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream words(line);
        Shot s;
        words >> s.name;
        for (std::string w; words >> w;)
            s.args.push_back(w);
        if (s.args.empty() || (s.args[0] != "plot" && s.args[0] != "lut"))
            s.args.insert(s.args.begin(), "render");
        shots.push_back(s);
    }
    return shots;
}

// The radiometry tests' scene: five models, four sigmas, a light off the axes.
GridScene radiometry_scene()
{
    GridScene scene;
    scene.rows = parse_model_list("lambert,on-full,on-full-l1,on-simple,on-simple-057");
    scene.sigmas = {0.0, 0.5, 1.0, 1.5};
    scene.light_theta_deg = 30;
    scene.light_phi_deg = 200;
    scene.rho = glm::dvec3(0.7);
    return scene;
}

// A pixel well inside a sphere: where its colour is in the image, pi * the reference at the
// exact normal at its centre, and the same with the normal's xy scaled (the mesh's facets).
struct Pixel {
    size_t index;
    double expected;
    std::function<double(double)> shade;
};

// Every pixel whose centre lies at most r - margin from a sphere's centre, in the layout's
// bottom-up coordinates, computed independently of the renderer (layout_grid and the double
// reference only).
template <typename Visit>
void for_each_inner_pixel(const GridScene& scene, int width, int height, double margin, Visit visit)
{
    const glm::dvec3 light = grid_light_direction(scene);
    const std::vector<SpherePlacement> spheres =
        layout_grid(int(scene.rows.size()), int(scene.sigmas.size()), width, height);
    for (const SpherePlacement& s : spheres) {
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                const double px = x + 0.5, py = height - 1 - y + 0.5; // pixel centre
                const double nx = (px - s.center_px.x) / s.radius_px;
                const double ny = (py - s.center_px.y) / s.radius_px;
                const double limit = (s.radius_px - margin) / s.radius_px;
                if (nx * nx + ny * ny > limit * limit)
                    continue;
                const auto shade = [&, nx, ny](double scale) {
                    const double sx = nx * scale, sy = ny * scale;
                    const glm::dvec3 n(sx, sy, std::sqrt(std::max(0.0, 1 - sx * sx - sy * sy)));
                    return kPi * evaluate(scene.rows[s.row], n, light, {0, 0, 1},
                                          scene.sigmas[s.column], scene.rho.y);
                };
                visit(Pixel{(size_t(y) * width + x) * 3, shade(1.0), shade});
            }
        }
    }
}

} // namespace

TEST_SUITE("render")
{
    TEST_CASE("every fully covered impostor pixel is pi * the reference at its exact normal, as "
              "points, as quads and as tiles")
    {
        // An independent check of the whole pipeline: light direction convention, E0 = pi,
        // albedo, the model of each row, the sigma of each column, linear output. The impostor's
        // normal is exact at the pixel centre, so every pixel the sphere covers wholly (centre at
        // most r - 1/2 from the sphere's) is the double reference there, to float rounding.
        // Three times: the grid's spheres, one sphere wider than llvmpipe's largest point (255
        // pixels), which the renderer draws as a quad, and a grid fine enough for tiles. Which
        // primitive is due is worked out here, from the GL's point range and the layout (a GPU's
        // points may be wide enough for both).
        const int width = 600, height = 400;
        GridScene one = radiometry_scene();
        one.rows.resize(1);
        one.sigmas = {0.7};
        // And a grid fine enough for tiles (20-pixel cells), the models and sigmas repeated.
        GridScene fine = radiometry_scene();
        const std::vector<Model> models = fine.rows;
        for (int k = 0; k < 3; ++k)
            fine.rows.insert(fine.rows.end(), models.begin(), models.end());
        for (int c = 0; c < 26; ++c)
            fine.sigmas.push_back(0.05 * c);
        for (const auto& [scene, least] :
             {std::pair{radiometry_scene(), 40000}, {one, 60000}, {fine, 100000}}) {
            platform::HeadlessContext context;
            Renderer renderer(ShaderLibrary(test::glsl_dir()), width, height);
            REQUIRE(renderer.geometry() == Geometry::impostor);
            GLfloat range[2] = {0, 0};
            glGetFloatv(GL_POINT_SIZE_RANGE, range);
            double widest = 0;
            for (const SpherePlacement& s :
                 layout_grid(int(scene.rows.size()), int(scene.sigmas.size()), width, height))
                widest = std::max(widest, 2 * (s.radius_px + 0.5));
            const double cell =
                grid_cells(int(scene.rows.size()), int(scene.sigmas.size()), width, height).cell_px;
            const std::string primitive = cell <= RenderOptions{}.tile_cell_px ? "impostor tiles"
                                          : widest <= range[1]                 ? "impostor points"
                                                                               : "impostor quads";
            CAPTURE(primitive);
            RenderInfo info;
            const Image image = renderer.render(scene, &info);
            REQUIRE(image.width == width);
            REQUIRE(image.height == height);
            CHECK(info.geometry.rfind(primitive, 0) == 0);
            double worst = 0;
            int checked = 0;
            for_each_inner_pixel(scene, width, height, 0.5, [&](const Pixel& p) {
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, std::abs(image.rgb[p.index + c] - p.expected));
                ++checked;
            });
            MESSAGE(primitive << ": max |pixel - pi * reference| = " << worst << " over " << checked
                              << " pixels");
            CHECK(checked > least);
            CHECK(worst <= 1e-5);
        }
    }

    TEST_CASE("a grid drawn as tiles is the grid drawn as points: every program's cells, runs "
              "that start and end mid-row")
    {
        // Tiles draw a program's cells as scissored rectangles, and each pixel reads its cell's
        // sphere from a texture: a rectangle a cell off, or the wrong sphere, shows the wrong
        // model, sigma or background, far beyond float rounding. The cells' models break the runs
        // of a row mid-way; a difference row and the tables are their own programs. Both
        // dispatches. Tiles compute the centre from the cell, and the roughness from sigma, in
        // float: the pixels agree to float rounding, not to the bit.
        GridScene scene;
        scene.rows = parse_model_list("lambert,on-full,on-simple+lut,eon,on-full+lut,chapter-full,"
                                      "on-simple,lambert,on-full,fujii");
        scene.sigmas.clear();
        for (int c = 0; c < 24; ++c)
            scene.sigmas.push_back(0.06 * c);
        scene.cell_models[{1, 5}] = {Model{ModelId::lambert}, ""};
        scene.cell_models[{1, 6}] = {Model{ModelId::lambert}, ""};
        scene.cell_models[{7, 0}] = {Model{ModelId::on_simple, true}, ""};
        scene.cell_models[{8, 23}] = {Model{ModelId::eon}, ""};
        scene.difference_rows = {3};
        scene.light_theta_deg = 50;
        scene.light_phi_deg = 30;
        // Twice more with the cells' edges between pixel centres: the label bands, an odd size
        // and the window's left inset; and a user model's row.
        GridScene banded = scene;
        banded.labels = true;
        banded.rows.push_back(
            parse_model("file:" + (test::source_dir() / "tests/data/user/on-full.glsl").string()));
        struct Layout {
            const GridScene* scene;
            int width, height;
            double inset;
        };
        platform::HeadlessContext context;
        for (const auto& [dispatch, layout] :
             {std::pair{Dispatch::per_model, Layout{&scene, 480, 200, 0}},
              {Dispatch::uniform_switch, Layout{&scene, 480, 200, 0}},
              {Dispatch::per_model, Layout{&banded, 557, 283, 37}},
              {Dispatch::uniform_switch, Layout{&banded, 557, 283, 37}}}) {
            CAPTURE(int(dispatch));
            CAPTURE(layout.width);
            RenderOptions points, tiles;
            points.dispatch = tiles.dispatch = dispatch;
            points.tile_cell_px = 0;
            const ShaderLibrary library(test::glsl_dir());
            Renderer as_points_renderer(library, layout.width, layout.height, points);
            Renderer as_tiles_renderer(library, layout.width, layout.height, tiles);
            as_points_renderer.set_left_inset(layout.inset);
            as_tiles_renderer.set_left_inset(layout.inset);
            RenderInfo as_points, as_tiles;
            const Image a = as_points_renderer.render(*layout.scene, &as_points);
            const Image b = as_tiles_renderer.render(*layout.scene, &as_tiles);
            CHECK(as_points.primitive == "points");
            REQUIRE(as_tiles.primitive == "tiles");
            CHECK(as_tiles.draws.size() == as_points.draws.size());
            double worst = 0;
            for (size_t i = 0; i < a.rgb.size(); ++i)
                worst = std::max(worst, double(std::abs(a.rgb[i] - b.rgb[i])));
            MESSAGE("max |tiles - points| = " << worst);
            // The tiles' centre, the cell's in float, and the points', the CPU's rounded to
            // float, differ by a few ulps of a coordinate below 1024 px (2.4e-4 px at most): a
            // silhouette pixel's coverage moves as much. A pixel given to the wrong cell's sphere
            // or program is off by 0.1 or more.
            CHECK(worst <= 3e-4);
        }
    }

    TEST_CASE("two spheres whose squares overlap only diagonally each keep their pixels")
    {
        // Where no two impostor squares overlap, a pixel outside its sphere's circle writes the
        // background. Two spheres set diagonally, their circles 63 pixels apart (2 r + 3) but
        // their squares overlapping: each pixel that one sphere alone leaves as the background
        // shows the other sphere alone. (A test by the circles' distance put B's square corner,
        // the background, over A's limb.)
        const int size = 200;
        const Model lambert{ModelId::lambert};
        const FreeSphere a{{0.3, 0.7}, 0.15, lambert, 0.0, glm::dvec3(0.8), ""};
        const double step = 63.0 / std::sqrt(2.0) / size;
        const FreeSphere b{{0.3 + step, 0.7 - step}, 0.15, lambert, 0.0, glm::dvec3(0.8), ""};
        const auto render = [&](const std::vector<FreeSphere>& spheres) {
            GridScene scene;
            scene.grid = false;
            scene.labels = false;
            scene.spheres = spheres;
            return Renderer(ShaderLibrary(test::glsl_dir()), size, size).render(scene).rgb;
        };
        platform::HeadlessContext context;
        const std::vector<float> both = render({a, b}), only_a = render({a}), only_b = render({b});
        const auto background = [](const std::vector<float>& rgb, size_t i) {
            return rgb[i] == Renderer::kBackground && rgb[i + 1] == Renderer::kBackground &&
                   rgb[i + 2] == Renderer::kBackground;
        };
        double worst = 0;
        int compared = 0;
        for (size_t i = 0; i < both.size(); i += 3) {
            const std::vector<float>* alone = background(only_b, i)   ? &only_a
                                              : background(only_a, i) ? &only_b
                                                                      : nullptr;
            if (!alone)
                continue;
            for (size_t c = 0; c < 3; ++c)
                worst = std::max(worst, double(std::abs(both[i + c] - (*alone)[i + c])));
            compared += !background(*alone, i);
        }
        CHECK(compared > 2 * 2800); // both discs, each about pi 30^2
        CHECK(worst <= 1e-6);
    }

    TEST_CASE("a sphere under half a pixel, centred on a pixel centre, shades that pixel finite")
    {
        // Its centre pixel is a silhouette pixel (coverage r + 1/2 < 1), where the rim's normal
        // divides by dist = 0: without the floor on that divisor, the pixel is NaN and not shown.
        struct Case {
            double radius_px;
            ModelId model;
            int x, y; // the centre pixel, from the bottom-left corner
        };
        const Case cases[] = {{0.25, ModelId::lambert, 16, 16},
                              {0.45, ModelId::lambert, 40, 16},
                              {0.25, ModelId::on_full, 16, 40},
                              {0.45, ModelId::on_full, 40, 40}};
        const int size = 64;
        GridScene scene;
        scene.grid = false;
        scene.labels = false;
        for (const Case& c : cases)
            scene.spheres.push_back({{(c.x + 0.5) / size, 1.0 - (c.y + 0.5) / size},
                                     c.radius_px / size,
                                     Model{c.model},
                                     0.5,
                                     glm::dvec3(0.8),
                                     ""});
        platform::HeadlessContext context;
        const std::vector<float> rgb =
            Renderer(ShaderLibrary(test::glsl_dir()), size, size).render(scene).rgb;
        for (const Case& c : cases) {
            CAPTURE(c.radius_px);
            CAPTURE(Model{c.model}.name());
            const float* pixel = &rgb[3 * (size_t(size - 1 - c.y) * size + c.x)]; // top row first
            for (int k = 0; k < 3; ++k) {
                CHECK(std::isfinite(pixel[k]));
                CHECK(pixel[k] > Renderer::kBackground); // lit, facing the viewer
            }
        }
    }

    TEST_CASE("the mesh geometry's pixels stay within its facets' bound of the reference")
    {
        // The renderer before impostors, still selectable (bench --geometry mesh): a pixel sees a
        // facet point p, shaded with p/|p|, whose xy is the true normal's scaled by 1/|p|. Every
        // triangle's vertices lie within one grid step of angle, 2 pi/segments, of each other, so
        // |p| >= cos(2 pi/segments). The tolerance is the largest change of the reference under
        // such scalings. Well inside the silhouette only: no MSAA blend.
        const int width = 600, height = 400;
        const GridScene scene = radiometry_scene();
        platform::HeadlessContext context;
        RenderOptions options;
        options.geometry = Geometry::mesh;
        Renderer renderer(ShaderLibrary(test::glsl_dir()), width, height, options);
        const Image image = renderer.render(scene);
        const std::vector<SpherePlacement> spheres = layout_grid(5, 4, width, height);
        const int segments = sphere_segments_for_radius(spheres.front().radius_px);
        const double inset = std::cos(2 * kPi / segments);
        double worst_excess = -1;
        int checked = 0;
        for_each_inner_pixel(
            scene, width, height, 0.2 * spheres.front().radius_px, [&](const Pixel& p) {
                double tolerance = 0; // over scalings in [1, 1/inset]
                for (int k = 1; k <= 8; ++k) {
                    const double scale = 1 + (1 / inset - 1) * k / 8;
                    tolerance = std::max(tolerance, std::abs(p.shade(scale) - p.expected));
                }
                tolerance += 1e-5; // float shading
                for (int c = 0; c < 3; ++c)
                    worst_excess = std::max(
                        worst_excess, std::abs(image.rgb[p.index + c] - p.expected) - tolerance);
                ++checked;
            });
        MESSAGE("max excess over the facet bound " << worst_excess << " over " << checked
                                                   << " pixels");
        CHECK(checked > 20000);
        CHECK(worst_excess <= 0);
    }

    TEST_CASE("RGBA16F is enough for 8-bit sRGB: its image encodes to within one code of RGBA32F's")
    {
        // The PNG and window path's colour target (render/renderer.h): half's relative step,
        // 2^-11, is finer than an sRGB code's everywhere, so only a value within that step of a
        // rounding boundary can land one code over.
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        GridScene scene;
        scene.rows = parse_model_list("lambert,on-full,chapter-simple,on-simple+lut");
        RenderOptions half;
        half.color_format = GL_RGBA16F;
        Renderer a(library, 640, 360), b(library, 640, 360, half);
        const Image full = a.render(scene), reduced = b.render(scene);
        const auto code = [](double v) {
            v = std::clamp(v, 0.0, 1.0);
            const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
            return int(std::lround(255 * s));
        };
        int worst = 0;
        size_t differ = 0;
        for (size_t i = 0; i < full.rgb.size(); ++i) {
            const int d = std::abs(code(full.rgb[i]) - code(reduced.rgb[i]));
            worst = std::max(worst, d);
            differ += d != 0;
        }
        MESSAGE(differ << " of " << full.rgb.size() << " channel values one code apart");
        CHECK(worst <= 1);
        CHECK(differ < full.rgb.size() / 20); // only values near a code's boundary
    }

    TEST_CASE("the committed screenshots and lesson figures match a fresh run at OpenImageIO's "
              "thresholds")
    {
        const fs::path out_dir =
            fs::path(ONLAB_TEST_OUTPUT) /
            ("screenshots-" + std::string(platform::platform_name(platform::default_platform())));
        fs::create_directories(out_dir);
        for (const char* dir : {"screenshots", "docs/lesson"}) {
            const std::vector<Shot> shots = manifest(test::source_dir() / dir);
            REQUIRE(shots.size() >= 3);
            for (const Shot& shot : shots) {
                CAPTURE(dir);
                CAPTURE(shot.name);
                const fs::path actual = out_dir / shot.name;
                // A lut line's image is its --preview (its --out, the table, is left aside).
                std::vector<std::string> args = {shot.args[0], "--out", actual.string()};
                if (shot.args[0] == "lut")
                    args = {"lut", "--out", actual.string() + ".exr", "--preview", actual.string()};
                args.insert(args.end(), shot.args.begin() + 1, shot.args.end());
                const test::RunResult r = test::run_onlab(args);
                REQUIRE_MESSAGE(r.exit_code == 0, r.err);
                // A GIF frame by frame: the same count, each within the thresholds.
                const fs::path golden = test::source_dir() / dir / shot.name;
                const int frames = test::subimages_of(golden);
                CHECK(frames >= 1);
                CHECK(test::subimages_of(actual) == frames);
                for (int k = 0; k < frames; ++k) {
                    CAPTURE(k);
                    const test::Comparison c = test::compare_images(
                        actual, golden,
                        out_dir / ("diff-" + fs::path(shot.name).stem().string() + "-" +
                                   std::to_string(k) + ".png"),
                        k);
                    if (!c.ok)
                        MESSAGE(c.message);
                    CHECK(c.ok);
                }
            }
        }
    }

    TEST_CASE("the same command renders the same bytes, with one llvmpipe thread or many")
    {
        const test::TempDir dir("determinism");
        const std::vector<std::string> common = {"render", "--size", "480x270", "--models",
                                                 "on-full,on-simple+lut,chapter-simple+lut"};
        auto render = [&](const std::string& name, const std::vector<std::string>& env) {
            std::vector<std::string> args = common;
            args.insert(args.end(), {"--out", (dir / name).string()});
            const test::RunResult r = test::run_onlab(args, "", env);
            REQUIRE_MESSAGE(r.exit_code == 0, r.err);
            return test::read_file(dir / name);
        };
        for (const char* ext : {".png", ".exr"}) {
            const std::string a = render(std::string("a") + ext, {});
            const std::string b = render(std::string("b") + ext, {});
            const std::string one = render(std::string("one") + ext, {"LP_NUM_THREADS=1"});
            CHECK(a.size() > 1000);
            CHECK(a == b);
            CHECK(a == one);
        }
    }

    TEST_CASE("a frame read back after the present pass sampled its texture is the finished frame")
    {
        // The window's screenshot: present() samples the colour texture, the next draw writes
        // it, and the read must wait for that draw. llvmpipe (Mesa 22.3) finds the earlier scene's
        // read of the texture first and does not wait for the later one's writes, so without the
        // renderer's own wait some reads held tiles only cleared (the window's stray pixels).
        // OSMesa in both suites: present() draws to the default framebuffer, which an EGL
        // surfaceless context has none of.
        platform::HeadlessContext context(platform::HeadlessPlatform::osmesa);
        Renderer renderer(ShaderLibrary(test::glsl_dir()), 800, 450);
        const GridScene scene;
        const std::vector<float> finished = renderer.render(scene).rgb;
        int torn = 0;
        for (int k = 0; k < 40; ++k) {
            renderer.present();
            torn += renderer.render(scene).rgb != finished;
        }
        CHECK(torn == 0);
    }

    TEST_CASE("a lookup texture is built only when a row uses one, and the right one")
    {
        platform::HeadlessContext context;
        // Cells of at least 45 px: points, whose frame has no table of its own.
        Renderer renderer(ShaderLibrary(test::glsl_dir()), 320, 180);
        GridScene scene;
        RenderInfo info;
        scene.rows = parse_model_list("lambert,on-full,on-simple,chapter-simple");
        renderer.render(scene, &info);
        CHECK(info.luts.empty());
        scene.rows = parse_model_list("lambert,on-simple+lut");
        renderer.render(scene, &info);
        REQUIRE(info.luts.size() == 1);
        CHECK(info.luts[0].rfind("onlab", 0) == 0);
        scene.rows = parse_model_list("chapter-simple+lut");
        renderer.render(scene, &info);
        REQUIRE(info.luts.size() == 1);
        CHECK(info.luts[0].rfind("chapter", 0) == 0);
        // The full model's RGBA table, with its size and bytes, beside onlab's sin*tan table.
        scene.rows = parse_model_list("on-simple+lut,on-full+lut,on-full-l1+lut");
        renderer.render(scene, &info);
        REQUIRE(info.textures.size() == 2);
        CHECK(info.textures[1].description.rfind("onlab full-model", 0) == 0);
        CHECK(info.textures[1].size == kFullLutSize);
        CHECK(std::string(info.textures[1].format) == "RGBA32F");
        CHECK(info.textures[1].bytes == size_t(kFullLutSize) * kFullLutSize * 16);
    }

    TEST_CASE("per-model programs, the LUT switch compiled in, draw what the uniform switch draws")
    {
        // A per-model program holds one side of the LUT switch (llvmpipe would run both sides of
        // a uniform's branch); the chapter's one program holds every model and both sides.
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        GridScene scene;
        scene.rows = parse_model_list("on-simple,on-simple+lut,chapter-simple+lut,on-full+lut,"
                                      "on-full-l1,on-full-l1+lut");
        // Cells of 60 px: points (tiles add ONLAB_TILES).
        Renderer own(library, 640, 360), uniform(library, 640, 360, {Dispatch::uniform_switch});
        RenderInfo info, one;
        const Image a = own.render(scene, &info), b = uniform.render(scene, &one);
        REQUIRE(info.programs.size() == scene.rows.size());
        CHECK(info.programs[1].name == "on-simple+lut");
        CHECK(info.programs[1].defines ==
              std::vector<std::string>{"ONLAB_IMPOSTOR", "ONLAB_MODEL 3", "ONLAB_USE_LUT 1"});
        CHECK(info.programs[4].defines ==
              std::vector<std::string>{"ONLAB_IMPOSTOR", "ONLAB_MODEL 2", "ONLAB_USE_LUT 0"});
        // The chapter's one program: the switch a uniform, so the draws name it.
        REQUIRE(one.programs.size() == 1);
        CHECK(one.programs[0].defines == std::vector<std::string>{"ONLAB_IMPOSTOR"});
        REQUIRE(one.draws.size() == scene.rows.size());
        CHECK(one.draws[0].program == "uniform switch");
        CHECK(one.draws[1].program == "uniform switch, LUT switch on");
        double worst = 0;
        for (size_t i = 0; i < a.rgb.size(); ++i)
            worst = std::max(worst, double(std::abs(a.rgb[i] - b.rgb[i])));
        MESSAGE("max |per-model - uniform switch| " << worst);
        CHECK(worst <= 1e-6); // a table's own error is up to 5e-4 (docs/tradeoff.md)
    }

    TEST_CASE("the difference view shows the full model's table error, and no error without it")
    {
        // on-full+lut against on-full: the heat map is the table's error, > 0 somewhere and within
        // the 2.5e-3 bound away from the limb; the arithmetic on-full against itself is 0.
        platform::HeadlessContext context;
        Renderer renderer(ShaderLibrary(test::glsl_dir()), 320, 160, {Dispatch::per_model, 1});
        GridScene scene;
        scene.rows = parse_model_list("on-full+lut,on-full");
        scene.sigmas = {1.0};
        scene.light_theta_deg = 60;
        scene.difference_rows = {0, 1};
        scene.difference_scale = 1e-3; // the heat map saturates at 1e-3
        const Image image = renderer.render(scene);
        const std::vector<SpherePlacement> spheres = layout_grid(2, 1, 320, 160);
        double lit[2] = {0, 0}; // the brightest heat well inside each sphere
        for (const SpherePlacement& sp : spheres)
            for (int y = 0; y < 160; ++y)
                for (int x = 0; x < 320; ++x) {
                    const double nx = (x + 0.5 - sp.center_px.x) / sp.radius_px,
                                 ny = (160 - 1 - y + 0.5 - sp.center_px.y) / sp.radius_px;
                    if (nx * nx + ny * ny > 0.8 * 0.8)
                        continue;
                    const size_t i = (size_t(y) * 320 + size_t(x)) * 3;
                    lit[sp.row] = std::max({lit[sp.row], double(image.rgb[i]),
                                            double(image.rgb[i + 1]), double(image.rgb[i + 2])});
                }
        MESSAGE("brightest heat: on-full+lut " << lit[0] << ", on-full " << lit[1]);
        CHECK(lit[1] == 0);
        CHECK(lit[0] > 0);
    }

    TEST_CASE("the literal chapter ports render without crashing, even at grazing light")
    {
        const test::TempDir dir("chapter_render");
        const test::RunResult r =
            test::run_onlab({"render", "--out", (dir / "c.exr").string(), "--size", "320x180",
                             "--models", "chapter-full,chapter-simple,chapter-simple+lut",
                             "--sigmas", "0,1,1.5707963", "--light", "89.9,0"});
        CHECK_MESSAGE(r.exit_code == 0, r.err);
        CHECK(fs::file_size(dir / "c.exr") > 0);
    }

    TEST_CASE("tessellation: a quarter-pixel silhouette, no finer")
    {
        for (double r : {10.0, 75.0, 200.0, 1000.0}) {
            const int n = sphere_segments_for_radius(r);
            CAPTURE(r);
            CHECK(r * (1 - std::cos(kPi / n)) <= 0.25);
            CHECK(r * (1 - std::cos(kPi / (n - 2))) > 0.25); // two fewer would be too coarse
        }
    }
}
