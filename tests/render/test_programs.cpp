// What the renderer's sphere programs read where: llvmpipe reads a uniform in a fragment shader at
// a far higher cost than a flat input (docs/tradeoff.md, the forms the shaders replaced), so the
// impostors' fragment shader reads none but its tables, and the frame's values reach it through
// impostor.vert.
#include <doctest/doctest.h>

#include <GL/glew.h>

#include <string>

#include "brdf/models.h"
#include "gl/gl.h"
#include "platform/headless.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "support.h"

using namespace onlab;

namespace {

// The program's active uniforms that its fragment shader reads, samplers left out: their names,
// each followed by a space.
std::string fragment_uniforms(GLuint program)
{
    GLint count = 0;
    glGetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    std::string names;
    for (GLint i = 0; i < count; ++i) {
        const GLenum props[] = {GL_REFERENCED_BY_FRAGMENT_SHADER, GL_TYPE};
        GLint values[2] = {0, 0};
        glGetProgramResourceiv(program, GL_UNIFORM, GLuint(i), 2, props, 2, nullptr, values);
        if (!values[0] || values[1] == GL_SAMPLER_2D || values[1] == GL_SAMPLER_3D)
            continue;
        char name[256] = {};
        glGetProgramResourceName(program, GL_UNIFORM, GLuint(i), sizeof name, nullptr, name);
        names += std::string(name) + " ";
    }
    return names;
}

} // namespace

TEST_SUITE("render")
{
    TEST_CASE("every model's impostor program reads no uniform in its fragment shader but tables")
    {
        platform::HeadlessContext context;
        REQUIRE(GLEW_ARB_program_interface_query); // GL 4.3's, and llvmpipe's
        const ShaderLibrary library(test::glsl_dir());
        GridScene scene;
        scene.rows = all_models();
        scene.rows.push_back(parse_model("unlit"));
        Renderer renderer(library, 96, 54);
        RenderInfo info;
        renderer.render(scene, &info);
        REQUIRE(info.programs.size() == scene.rows.size()); // one per model, +lut its own
        for (const RenderInfo::ProgramUse& p : info.programs) {
            CAPTURE(p.name);
            const gl::Program program(library, "impostor.vert", "sphere.frag", p.defines);
            CHECK(fragment_uniforms(program.get()) == "");
            // The frame's light is still the program's uniform: impostor.vert reads it.
            if (p.name != "unlit")
                CHECK(program.uniform("onlab_light_dir") >= 0);
        }
        // The query finds such a uniform where there is one: the mesh's fragment shader reads
        // the light itself.
        const gl::Program mesh(library, "sphere.vert", "sphere.frag", {"ONLAB_MODEL 0"});
        CHECK(fragment_uniforms(mesh.get()).find("onlab_light_dir ") != std::string::npos);
    }
}
