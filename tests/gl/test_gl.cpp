// gl/gl.h: a program whose link fails and a pending GL error, each named in the message it throws
// (a user program's: tests/user/test_user_program.cpp).
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdio>

#include "base/errors.h"
#include "gl/gl.h"
#include "gl/glew_routing.h"
#include "platform/headless.h"
#include "support.h"
#include "usage_error.h"

using namespace onlab;

namespace {

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

// Each stage compiles alone; the link fails: the fragment stage's input has another type than
// the vertex stage's output of its name. (An input that no output feeds is no link error to
// Mesa 22's GLSL 3.30: it links, the input undefined.)
const char* const kVertex = "#version 330 core\nout vec2 shared_v;\n"
                            "void main() { shared_v = vec2(1.0); gl_Position = vec4(0.0); }\n";
const char* const kFragment = "#version 330 core\nin vec3 shared_v;\nout vec4 color;\n"
                              "void main() { color = vec4(shared_v, 1.0); }\n";

void dummy_entry() {}

// A platform that gives every GL 1.1 entry but glViewport (a stand-in, never called), and one
// that gives none.
void (*all_but_viewport(const char* name))()
{
    return std::string(name) == "glViewport" ? nullptr : &dummy_entry;
}
void (*nothing(const char*))() { return nullptr; }

} // namespace

TEST_SUITE("gl")
{
    TEST_CASE("a built-in program whose link fails names both files and the driver's log")
    {
        const test::TempDir dir("gl_link");
        test::write_file(dir / "a.vert", kVertex);
        test::write_file(dir / "b.frag", kFragment);
        platform::HeadlessContext context;
        const ShaderLibrary library(dir.path());
        const std::string m = test::usage_error([&] { gl::Program(library, "a.vert", "b.frag"); });
        CAPTURE(m);
        CHECK(m.rfind("glsl/a.vert + glsl/b.frag: link failed: ", 0) == 0);
        CHECK(contains(m, "shared_v")); // the driver's log, which names the variable
    }

    TEST_CASE("check_error names what failed and the pending GL error, and clears it")
    {
        platform::HeadlessContext context;
        CHECK_NOTHROW(gl::check_error("nothing pending"));
        glBindTexture(0x1234, 0); // no such target: GL_INVALID_ENUM
        CHECK_THROWS_WITH_AS(gl::check_error("bind"), "bind: GL error 0x0500", std::runtime_error);
        CHECK_NOTHROW(gl::check_error("read once")); // glGetError cleared it
        GLuint name = 0;
        glGenTextures(-1, &name); // a negative count: GL_INVALID_VALUE
        CHECK_THROWS_WITH_AS(gl::check_error("gen"), "gen: GL error 0x0501", std::runtime_error);
    }

    TEST_CASE("gl::load_gl11 names the first entry the platform does not give, the table kept")
    {
        platform::HeadlessContext context;
        const gl::Gl11Table before = gl::gl11_table;
        CHECK_THROWS_WITH_AS(gl::load_gl11(&all_but_viewport),
                             "the GL platform gives no glViewport", EnvironmentError);
        CHECK_THROWS_WITH_AS(gl::load_gl11(&nothing), "the GL platform gives no glBindTexture",
                             EnvironmentError);
        // Nothing half-loaded: the context's entries still answer.
        CHECK((gl::gl11_table.Viewport == before.Viewport));
        CHECK((gl::gl11_table.BindTexture == before.BindTexture));
        glViewport(0, 0, 1, 1);
        CHECK_NOTHROW(gl::check_error("after a failed load"));
    }

    TEST_CASE("init_glew throws GLEW's message when glewInit fails")
    {
        // No loader and no GLX context (none here: OSMesa's and EGL's are invisible to GLX):
        // GLX's lookup gives GLEW a glGetString that answers nothing.
        const std::string said = test::said_in_child([] {
            try {
                gl::init_glew(nullptr);
                return std::string("no error");
            } catch (const EnvironmentError& e) {
                return std::string(e.what());
            }
        });
        CHECK(said == "glewInit failed: Missing GL version");
    }
}
