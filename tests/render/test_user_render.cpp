// User models (file:PATH) in the renderer: copies of onlab's models as user files render as the
// double reference of the model they copy (the check the built-in rows pass), @param values reach
// the pixels, the uniform-switch renderer and the mesh draw them through programs of their own,
// the difference view refuses them, and a reload reads the user's file anew (keeping the last
// good program when it breaks).
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include "base/numbers.h"
#include "brdf/models.h"
#include "platform/headless.h"
#include "render/renderer.h"
#include "scene/layout.h"
#include "scene/scene.h"
#include "support.h"
#include "usage_error.h"

using namespace onlab;
namespace fs = std::filesystem;

namespace {

std::string user_path(const std::string& name)
{
    return (test::source_dir() / "tests/data/user" / name).string();
}

Model user_model(const std::string& name) { return parse_model("file:" + user_path(name)); }

GridScene scene_of(std::vector<Model> rows)
{
    GridScene scene;
    scene.rows = std::move(rows);
    scene.sigmas = {0.0, 0.5, 1.0, 1.5};
    scene.light_theta_deg = 30;
    scene.light_phi_deg = 200;
    scene.rho = glm::dvec3(0.7);
    return scene;
}

// The largest |pixel - scale * pi * reference(row)| over the pixels every sphere covers wholly
// (centre at most r - 1/2 from the sphere's), the layout and the double reference computed here,
// independently of the renderer; `reference[row]` is the built-in model row `row` copies.
double worst_against(const Image& image, const GridScene& scene,
                     const std::vector<Model>& reference, double scale, int* checked)
{
    const glm::dvec3 light = grid_light_direction(scene);
    double worst = 0;
    for (const SpherePlacement& s :
         layout_grid(int(scene.rows.size()), int(scene.sigmas.size()), image.width, image.height)) {
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const double nx = (x + 0.5 - s.center_px.x) / s.radius_px;
                const double ny = (image.height - 1 - y + 0.5 - s.center_px.y) / s.radius_px;
                const double limit = (s.radius_px - 0.5) / s.radius_px;
                if (nx * nx + ny * ny > limit * limit)
                    continue;
                const glm::dvec3 n(nx, ny, std::sqrt(std::max(0.0, 1 - nx * nx - ny * ny)));
                const double expected = scale * kPi *
                                        evaluate(reference[size_t(s.row)], n, light, {0, 0, 1},
                                                 scene.sigmas[size_t(s.column)], scene.rho.y);
                const size_t at = (size_t(y) * image.width + x) * 3;
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, std::abs(image.rgb[at + c] - expected));
                ++*checked;
            }
    }
    return worst;
}

} // namespace

TEST_SUITE("render")
{
    TEST_CASE("user copies of onlab's models render as the double reference of the model copied")
    {
        // The built-in rows' own check (test_renderer.cpp): every wholly covered pixel is pi *
        // the reference at its exact normal, to float rounding (1e-5). The copies in
        // tests/data/user are onlab's GLSL in user files; drawn through their own programs they
        // must pass it against the built-in model's C++ reference.
        platform::HeadlessContext context;
        const std::vector<Model> builtin = parse_model_list("lambert,on-full,on-simple,eon");
        const GridScene scene = scene_of({user_model("lambert.glsl"), user_model("on-full.glsl"),
                                          user_model("on-simple.glsl"), user_model("eon.glsl")});
        Renderer renderer(ShaderLibrary(test::glsl_dir()), 600, 400);
        RenderInfo info;
        const Image image = renderer.render(scene, &info);
        int checked = 0;
        const double worst = worst_against(image, scene, builtin, 1.0, &checked);
        MESSAGE("user copies: max |pixel - pi * reference| = " << worst << " over " << checked
                                                               << " pixels");
        CHECK(checked > 30000);
        CHECK(worst <= 1e-5);
        // ... and the same pixels as the built-in rows, to float rounding.
        const Image own = renderer.render(scene_of(builtin));
        float apart = 0;
        for (size_t k = 0; k < own.rgb.size(); ++k)
            apart = std::max(apart, std::abs(own.rgb[k] - image.rgb[k]));
        MESSAGE("user copies against the built-in rows: max |difference| = " << apart);
        CHECK(apart <= 1e-6f);
        REQUIRE(info.user_programs.size() == 4);
        CHECK(info.user_programs[1].model == "file:" + user_path("on-full.glsl"));
        REQUIRE(info.user_programs[1].files.size() == 2); // the file and its lib/ include
        CHECK(info.user_programs[1].files[1].find("lib/oren_nayar.glsl") != std::string::npos);
        for (const RenderInfo::ProgramUse& p : info.programs) // no variant of onlab's library
            CHECK(p.defines == std::vector<std::string>{"ONLAB_IMPOSTOR"});
    }

    TEST_CASE("a @param takes the scene's value, else its default, and --report says which")
    {
        platform::HeadlessContext context;
        Renderer renderer(ShaderLibrary(test::glsl_dir()), 300, 150);
        GridScene scene = scene_of({user_model("render/gain.glsl")});
        const std::vector<Model> lambert = {Model{ModelId::lambert}};
        for (const double gain : {-1.0, 0.5, 2.0}) { // -1: not given, the default (1)
            CAPTURE(gain);
            scene.user_params.clear();
            if (gain >= 0)
                scene.user_params["gain"] = gain;
            RenderInfo info;
            const Image image = renderer.render(scene, &info);
            int checked = 0;
            const double worst =
                worst_against(image, scene, lambert, gain >= 0 ? gain : 1.0, &checked);
            CHECK(checked > 1000);
            CHECK(worst <= 1e-5);
            REQUIRE(info.user_programs.size() == 1);
            REQUIRE(info.user_programs[0].params.size() == 1);
            CHECK(info.user_programs[0].params[0].name == "gain");
            CHECK(info.user_programs[0].params[0].value == (gain >= 0 ? gain : 1.0));
            CHECK(info.user_programs[0].given[0] == (gain >= 0));
            CHECK(info.user_programs[0].params[0].min == 0);
            CHECK(info.user_programs[0].params[0].max == 2);
        }
    }

    TEST_CASE("the uniform switch and the mesh draw a user row through a program of its own")
    {
        platform::HeadlessContext context;
        const GridScene scene = scene_of({Model{ModelId::on_full}, user_model("on-full.glsl")});
        RenderOptions per_model;
        per_model.color_format = GL_RGBA32F;
        Renderer reference(ShaderLibrary(test::glsl_dir()), 400, 200, per_model);
        const Image expected = reference.render(scene);
        RenderOptions options;
        options.dispatch = Dispatch::uniform_switch;
        Renderer renderer(ShaderLibrary(test::glsl_dir()), 400, 200, options);
        RenderInfo info;
        const Image image = renderer.render(scene, &info);
        REQUIRE(info.programs.size() == 2);
        CHECK(info.programs[0].name == "uniform switch");
        CHECK(info.programs[1].name == "file:" + user_path("on-full.glsl"));
        REQUIRE(info.user_programs.size() == 1);
        CHECK(info.user_programs[0].note.find("uniform switch holds no user code") !=
              std::string::npos);
        // The user's row as the per-model renderer draws it (the switch's own row may differ
        // from the per-model program's by its compiler's rounding).
        float apart = 0;
        for (size_t k = expected.rgb.size() / 2; k < expected.rgb.size(); ++k)
            apart = std::max(apart, std::abs(expected.rgb[k] - image.rgb[k]));
        CHECK(apart == 0.0f);

        RenderOptions mesh;
        mesh.geometry = Geometry::mesh;
        Renderer mesh_renderer(ShaderLibrary(test::glsl_dir()), 400, 200, mesh);
        RenderInfo mesh_info;
        mesh_renderer.render(scene, &mesh_info);
        REQUIRE(mesh_info.programs.size() == 2);
        CHECK(mesh_info.programs[1].defines.empty()); // no ONLAB_IMPOSTOR, no library variant
        CHECK(mesh_info.vertices_drawn > 0);
    }

    TEST_CASE("a user model in the difference view is refused in one line, naming why")
    {
        platform::HeadlessContext context;
        Renderer renderer(ShaderLibrary(test::glsl_dir()), 200, 100);
        GridScene scene = scene_of({Model{ModelId::lambert}, user_model("on-full.glsl")});
        scene.difference_rows = {1};
        const std::string row = test::usage_error([&] { renderer.render(scene); });
        CHECK(row.find("in a difference row") != std::string::npos);
        CHECK(row.find("holds no onlab BRDF code") != std::string::npos);
        CHECK(row.find('\n') == std::string::npos);
        CHECK(test::usage_error([&] { check_user_difference(scene); }) ==
              "difference row 1: " + row);
        scene.difference_rows = {0};
        scene.difference_reference = user_model("on-full.glsl");
        CHECK(test::usage_error([&] { renderer.render(scene); }).find("as the reference") !=
              std::string::npos);
        CHECK(test::usage_error([&] { check_user_difference(scene); }).find("as the reference") !=
              std::string::npos);
        scene.difference_rows.clear(); // an unused reference is no refusal
        CHECK_NOTHROW(check_user_difference(scene));
        CHECK_NOTHROW(renderer.render(scene));
    }

    TEST_CASE("a reload reads the user's file anew, and a broken one keeps the last good program")
    {
        const test::TempDir dir("user_reload");
        const fs::path file = dir / "gain.glsl";
        fs::copy_file(user_path("render/gain.glsl"), file);
        platform::HeadlessContext context;
        Renderer renderer(ShaderLibrary(test::glsl_dir()), 200, 100);
        const GridScene scene = scene_of({parse_model("file:" + file.string())});
        const Image before = renderer.render(scene);
        // The default 1 becomes 2: the same program key, its file read anew.
        std::string text = test::read_file(file);
        text.replace(text.find("@param(0, 2, 1)"), 15, "@param(0, 2, 2)");
        std::ofstream(file) << text;
        renderer.reload_programs();
        const Image doubled = renderer.render(scene);
        const std::vector<Model> lambert = {Model{ModelId::lambert}};
        int checked = 0;
        CHECK(worst_against(before, scene, lambert, 1.0, &checked) <= 1e-5);
        CHECK(worst_against(doubled, scene, lambert, 2.0, &checked) <= 1e-5);
        CHECK(checked > 1000);
        const size_t lines = test::lines_of(text).size();
        std::ofstream(file, std::ios::app) << "this is not glsl\n";
        const std::string error = test::usage_error([&] { renderer.reload_programs(); });
        CHECK(error.rfind(file.string() + ":" + std::to_string(lines + 1) + ":", 0) == 0);
        CHECK(error.find('\n') == std::string::npos);
        const Image kept = renderer.render(scene); // the last good program, and its shader
        CHECK(kept.rgb == doubled.rgb);
        REQUIRE(renderer.user_files().size() == 1);
        CHECK(renderer.user_files()[0] == file);
    }
}
