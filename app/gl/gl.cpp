// GL object owners, program building with mapped compile errors, and error checks.
#include <optional>
#include <stdexcept>
#include <vector>

#include "base/errors.h"
#include "base/format.h"
#include "base/parse.h"
#include "base/watchdog.h"
#include "gl/gl.h"

namespace onlab::gl {

namespace {

void delete_buffer(GLuint n) { glDeleteBuffers(1, &n); }
void delete_vertex_array(GLuint n) { glDeleteVertexArrays(1, &n); }
void delete_texture(GLuint n) { glDeleteTextures(1, &n); }
void delete_framebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
void delete_renderbuffer(GLuint n) { glDeleteRenderbuffers(1, &n); }
void delete_shader(GLuint n) { glDeleteShader(n); }
void delete_program(GLuint n) { glDeleteProgram(n); }

std::string info_log(GLuint object, bool is_program)
{
    GLint length = 0;
    if (is_program)
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(std::max(length, 1)));
    if (is_program)
        glGetProgramInfoLog(object, length, nullptr, log.data());
    else
        glGetShaderInfoLog(object, length, nullptr, log.data());
    return std::string(log.data());
}

// The log's first `max` bytes without the newline the driver ends it with (printable would show
// it as "\n").
std::string trimmed(const std::string& log, size_t max)
{
    std::string text = log.substr(0, max);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
        text.pop_back();
    return text;
}

Object compile(const ShaderLibrary& library, GLenum stage, const std::string& path,
               const std::vector<std::string>& defines, const UserBrdf* user)
{
    const ExpandedSource source = library.load(path, defines, user);
    Object shader(glCreateShader(stage), delete_shader);
    const char* text = source.text.c_str();
    glShaderSource(shader.get(), 1, &text, nullptr);
    glCompileShader(shader.get());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        const std::string log = source.translate_log(info_log(shader.get(), false));
        if (!log.empty())
            throw UsageError(log);
        throw UsageError(user ? printable(user->path) + ": compile failed (glsl/" + path + ")"
                              : "glsl/" + path + ": compile failed");
    }
    return shader;
}

} // namespace

Object make_buffer()
{
    GLuint n = 0;
    glGenBuffers(1, &n);
    return Object(n, delete_buffer);
}
Object make_vertex_array()
{
    GLuint n = 0;
    glGenVertexArrays(1, &n);
    return Object(n, delete_vertex_array);
}
Object make_texture()
{
    GLuint n = 0;
    glGenTextures(1, &n);
    return Object(n, delete_texture);
}
Object make_framebuffer()
{
    GLuint n = 0;
    glGenFramebuffers(1, &n);
    return Object(n, delete_framebuffer);
}
Object make_renderbuffer()
{
    GLuint n = 0;
    glGenRenderbuffers(1, &n);
    return Object(n, delete_renderbuffer);
}

Program::Program(const ShaderLibrary& library, const std::string& vertex,
                 const std::string& fragment, const std::vector<std::string>& defines)
    : Program(library, vertex, fragment, defines, nullptr)
{
}

Program::Program(const ShaderLibrary& library, const std::string& vertex,
                 const std::string& fragment, const std::vector<std::string>& defines,
                 const UserBrdf* user)
{
    // A user's source through llvmpipe's compiler, which has no watchdog: bounded here, where
    // every user program is compiled, so that no caller can forget it.
    std::optional<Watchdog> dog;
    if (user)
        dog.emplace(user->compile_seconds,
                    printable("file:" + user->path) + ": compiling and linking took over " +
                        format_number(user->compile_seconds) + " s (--compile-timeout)");
    const Object vs = compile(library, GL_VERTEX_SHADER, vertex, defines, user);
    const Object fs = compile(library, GL_FRAGMENT_SHADER, fragment, defines, user);
    program_ = Object(glCreateProgram(), delete_program);
    glAttachShader(program_.get(), vs.get());
    glAttachShader(program_.get(), fs.get());
    glLinkProgram(program_.get());
    GLint ok = GL_FALSE;
    glGetProgramiv(program_.get(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE && user) // one line: the log may span several
        throw UsageError(printable(user->path) + ": link failed (glsl/" + vertex + " + glsl/" +
                         fragment +
                         "): " + printable(trimmed(info_log(program_.get(), true), 300)));
    if (ok != GL_TRUE)
        throw UsageError("glsl/" + vertex + " + glsl/" + fragment +
                         ": link failed: " + info_log(program_.get(), true));
    glDetachShader(program_.get(), vs.get());
    glDetachShader(program_.get(), fs.get());
}

void check_error(const char* what)
{
    const GLenum e = glGetError();
    if (e != GL_NO_ERROR)
        throw std::runtime_error(std::string(what) + ": GL error " + format_text("0x%04x", e));
}

std::string renderer_string()
{
    const GLubyte* s = glGetString(GL_RENDERER);
    return s ? reinterpret_cast<const char*>(s) : "";
}

std::string version_string()
{
    const GLubyte* s = glGetString(GL_VERSION);
    return s ? reinterpret_cast<const char*>(s) : "";
}

} // namespace onlab::gl
