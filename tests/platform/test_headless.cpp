// The OSMesa backend and the GLEW routing that makes it work.
#include <doctest/doctest.h>

#include <stdexcept>

#include <GL/glew.h>

#include "gl/glew_routing.h"
#include "platform/headless.h"
#include "gl/gl.h"

using namespace onlab;

TEST_SUITE("headless")
{
    TEST_CASE("OSMesa gives a 3.3 core context with GLEW loaded through the routing")
    {
        platform::HeadlessContext context;
        MESSAGE(context.description());
        CHECK(GLEW_VERSION_3_3);
        GLint major = 0, minor = 0, mask = 0;
        glGetIntegerv(GL_MAJOR_VERSION, &major);
        glGetIntegerv(GL_MINOR_VERSION, &minor);
        glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
        CHECK(major * 10 + minor >= 33);
        CHECK((mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
        // Entry points GLEW loads (not exported GL 1.1 symbols) must be real and work.
        REQUIRE(reinterpret_cast<void*>(glCreateShader) != nullptr);
        REQUIRE(reinterpret_cast<void*>(glGenFramebuffers) != nullptr);
        const gl::Object fbo = gl::make_framebuffer();
        CHECK(fbo.get() != 0);
        CHECK(glGetError() == GL_NO_ERROR);
        CHECK(gl::renderer_string().find("llvmpipe") != std::string::npos);
    }

    TEST_CASE("without the routing, GLX's lookup gives GLEW nothing usable under OSMesa")
    {
        // This is the premise of gl/glew_routing.cpp: if it ever stops holding (a GLEW
        // built for OSMesa or EGL), the routing can go.
        platform::HeadlessContext context(platform::HeadlessPlatform::osmesa);
        using GetString = const GLubyte* (*)(GLenum);
        const auto glx_get_string =
            reinterpret_cast<GetString>(gl::glx_get_proc_address("glGetString"));
        const bool unusable = glx_get_string == nullptr || glx_get_string(GL_VERSION) == nullptr;
        CHECK(unusable);
    }

    TEST_CASE("both headless platforms give a 3.3 core context, and name themselves")
    {
        for (platform::HeadlessPlatform p :
             {platform::HeadlessPlatform::osmesa, platform::HeadlessPlatform::egl}) {
            platform::HeadlessContext context(p);
            CAPTURE(context.description());
            CHECK(GLEW_VERSION_3_3);
            CHECK(context.description().rfind(platform::platform_name(p), 0) == 0);
            // A GL 1.1 entry point and a GLEW one, both from this platform, both working.
            GLint max_size = 0;
            glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
            CHECK(max_size >= 1024);
            const gl::Object texture = gl::make_texture();
            CHECK(texture.get() != 0);
            CHECK(glGetError() == GL_NO_ERROR);
        }
        CHECK_THROWS_AS(platform::parse_platform("vulkan"), std::runtime_error);
    }

    TEST_CASE("contexts can be created and destroyed one after another")
    {
        for (int i = 0; i < 3; ++i) {
            platform::HeadlessContext context;
            CHECK(GLEW_VERSION_3_3);
        }
    }
}
