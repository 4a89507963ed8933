// OpenGL through GLEW, and RAII owners for GL object names (no naked glDelete* paths).
#pragma once

#include <GL/glew.h>

#include "gl/gl11.h"

#include <string>
#include <utility>

#include "gl/shader_source.h"

namespace onlab::gl {

// Owns one GL object name and deletes it with the right call.
class Object {
  public:
    using Deleter = void (*)(GLuint);
    Object() = default;
    Object(GLuint name, Deleter deleter) : name_(name), deleter_(deleter) { live_ += name != 0; }
    Object(Object&& o) noexcept : name_(std::exchange(o.name_, 0)), deleter_(o.deleter_) {}
    Object& operator=(Object&& o) noexcept
    {
        if (this != &o) {
            reset();
            name_ = std::exchange(o.name_, 0);
            deleter_ = o.deleter_;
        }
        return *this;
    }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    ~Object() { reset(); }

    GLuint get() const { return name_; }
    explicit operator bool() const { return name_ != 0; }
    // How many names all Objects own now (the window's soak prints it: a leak shows as growth).
    static long live() { return live_; }

  private:
    void reset()
    {
        if (name_ != 0 && deleter_ != nullptr)
            deleter_(name_);
        if (name_ != 0)
            --live_;
        name_ = 0;
    }
    inline static long live_ = 0; // one GL context's thread touches these
    GLuint name_ = 0;
    Deleter deleter_ = nullptr;
};

Object make_buffer();
Object make_vertex_array();
Object make_texture();
Object make_framebuffer();
Object make_renderbuffer();

// A linked program from a vertex and a fragment shader of the glsl directory. A compile or link
// failure throws UsageError with glsl/<file>:<line>: <message> lines and the failing source line.
class Program {
  public:
    Program(const ShaderLibrary& library, const std::string& vertex, const std::string& fragment,
            const std::vector<std::string>& defines = {});
    // A user model's program: `user` compiled after onlab's text (ShaderLibrary::load); compile and
    // link errors in one line, naming PATH:LINE in the user's file.
    Program(const ShaderLibrary& library, const std::string& vertex, const std::string& fragment,
            const std::vector<std::string>& defines, const UserBrdf* user);
    GLuint get() const { return program_.get(); }
    GLint uniform(const char* name) const { return glGetUniformLocation(program_.get(), name); }

  private:
    Object program_;
};

// Throws std::runtime_error naming `what` and the GL error, if one is pending.
void check_error(const char* what);

// GL_RENDERER, GL_VERSION as strings ("" before a context exists).
std::string renderer_string();
std::string version_string();

} // namespace onlab::gl
