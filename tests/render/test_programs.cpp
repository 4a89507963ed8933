// What the renderer's sphere programs read where: llvmpipe reads a uniform in a fragment shader at
// a far higher cost than a flat input (docs/tradeoff.md, the forms the shaders replaced), so each
// model's impostor program reads none in its fragment shader but its tables, and the frame's
// values reach it through impostor.vert. The uniforms that stay are listed: the difference view's
// scale and the chapter's one program's switches (a user model's @params are its own).
#include <doctest/doctest.h>

#include <GL/glew.h>

#include <algorithm>
#include <string>
#include <vector>

#include "brdf/models.h"
#include "gl/gl.h"
#include "platform/headless.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "support.h"

using namespace onlab;

namespace {

bool is_sampler(GLenum type)
{
    switch (type) {
    case GL_SAMPLER_1D:
    case GL_SAMPLER_2D:
    case GL_SAMPLER_3D:
    case GL_SAMPLER_CUBE:
    case GL_SAMPLER_2D_ARRAY:
    case GL_SAMPLER_BUFFER:
    case GL_SAMPLER_2D_RECT:
    case GL_INT_SAMPLER_2D:
    case GL_UNSIGNED_INT_SAMPLER_2D: return true;
    default: return false;
    }
}

// The program's active uniforms that its fragment shader reads, samplers left out: their names
// in order, each followed by a space.
std::string fragment_uniforms(GLuint program)
{
    GLint count = 0;
    glGetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    std::vector<std::string> names;
    for (GLint i = 0; i < count; ++i) {
        const GLenum props[] = {GL_REFERENCED_BY_FRAGMENT_SHADER, GL_TYPE, GL_NAME_LENGTH};
        GLint values[3] = {0, 0, 0};
        glGetProgramResourceiv(program, GL_UNIFORM, GLuint(i), 3, props, 3, nullptr, values);
        if (!values[0] || is_sampler(GLenum(values[1])))
            continue;
        std::string name(size_t(std::max(values[2], 1)), '\0'); // the length counts the NUL
        glGetProgramResourceName(program, GL_UNIFORM, GLuint(i), values[2], nullptr, name.data());
        name.pop_back();
        names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    std::string joined;
    for (const std::string& n : names)
        joined += n + " ";
    return joined;
}

// The fragment uniforms of every program that `renderer` compiles for `scene`, by program name.
std::vector<std::pair<std::string, std::string>>
programs_read(const ShaderLibrary& library, Renderer& renderer, const GridScene& scene)
{
    RenderInfo info;
    renderer.render(scene, &info);
    std::vector<std::pair<std::string, std::string>> read;
    for (const RenderInfo::ProgramUse& p : info.programs) {
        REQUIRE(std::find(p.defines.begin(), p.defines.end(), "ONLAB_IMPOSTOR") != p.defines.end());
        const gl::Program program(library, "impostor.vert", "sphere.frag", p.defines);
        read.emplace_back(p.name, fragment_uniforms(program.get()));
        // The frame's light is still the program's uniform: impostor.vert reads it.
        if (p.name != "unlit")
            CHECK(program.uniform("onlab_light_dir") >= 0);
    }
    return read;
}

} // namespace

TEST_SUITE("render")
{
    TEST_CASE("every model's impostor program reads no uniform in its fragment shader but tables")
    {
        platform::HeadlessContext context;
        REQUIRE(GLEW_ARB_program_interface_query); // GL 4.3's, and llvmpipe's
        const ShaderLibrary library(test::glsl_dir());
        RenderOptions impostors;
        impostors.geometry = Geometry::impostor;
        GridScene scene;
        scene.rows = all_models();
        scene.rows.push_back(parse_model("unlit"));
        Renderer renderer(library, 96, 54, impostors);
        const auto read = programs_read(library, renderer, scene);
        REQUIRE(read.size() == scene.rows.size()); // one per model, +lut its own
        for (const auto& [name, uniforms] : read) {
            CAPTURE(name);
            CHECK(uniforms == "");
        }
        // The same programs drawing tiles (a grid of cells that tiles draw: larger than the
        // squares of r + 1/2), whose fragment shaders read their sphere from a texture buffer.
        RenderOptions tiles = impostors;
        tiles.tile_cell_px = 1e9;
        Renderer tiled(library, 640, 480, tiles);
        RenderInfo info;
        tiled.render(scene, &info);
        REQUIRE(info.geometry.rfind("impostor tiles", 0) == 0);
        const auto tiled_read = programs_read(library, tiled, scene);
        REQUIRE(tiled_read.size() == scene.rows.size());
        for (const auto& [name, uniforms] : tiled_read) {
            CAPTURE(name);
            CHECK(uniforms == "");
        }
        // The uniforms that stay: the difference view's scale, and the chapter's one program's
        // model and LUT switches.
        GridScene difference;
        difference.rows = parse_model_list("on-full+lut");
        difference.difference_rows = {0};
        const auto diff = programs_read(library, renderer, difference);
        REQUIRE(diff.size() == 1);
        CHECK(diff[0].second == "onlab_difference_scale ");
        RenderOptions chapter = impostors;
        chapter.dispatch = Dispatch::uniform_switch;
        Renderer one(library, 96, 54, chapter);
        const auto switched = programs_read(library, one, scene);
        REQUIRE(switched.size() == 1);
        CHECK(switched[0].second == "onlab_model onlab_use_lut ");
        // The query finds such a uniform where there is one: the mesh's fragment shader reads
        // the light itself.
        const gl::Program mesh(library, "sphere.vert", "sphere.frag", {"ONLAB_MODEL 0"});
        CHECK(fragment_uniforms(mesh.get()).find("onlab_light_dir ") != std::string::npos);
    }
}
