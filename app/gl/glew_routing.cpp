// The one place that makes Debian's GLX-built GLEW load from OSMesa (and, later, EGL).
//
// libGLEW calls glXGetProcAddressARB through the PLT; this executable defines that symbol, and
// the dynamic linker binds a library's references to the executable's definition first. While a
// loader is set, gl* names are answered by it; everything else (and every name while no loader is
// set, as under GLFW's GLX context) goes on to the real GLX function, found with RTLD_NEXT.
#include "gl/glew_routing.h"

#include <dlfcn.h>

#include <GL/glew.h>

#include <cstring>
#include <string>

#include "base/errors.h"
#include "gl/gl11.h"

namespace {

// Process-wide by nature: the interposed C symbol below has no context argument to carry it.
onlab::gl::ProcLoader g_loader = nullptr;

onlab::gl::GlProc real_glx_lookup(const unsigned char* name)
{
    using Lookup = onlab::gl::GlProc (*)(const unsigned char*);
    static const auto real = reinterpret_cast<Lookup>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
    return real ? real(name) : nullptr;
}

} // namespace

extern "C" onlab::gl::GlProc glXGetProcAddressARB(const unsigned char* name)
{
    const char* s = reinterpret_cast<const char*>(name);
    if (g_loader != nullptr && std::strncmp(s, "gl", 2) == 0 && std::strncmp(s, "glX", 3) != 0)
        return g_loader(s);
    return real_glx_lookup(name);
}

namespace onlab::gl {

void init_glew(ProcLoader loader)
{
    g_loader = loader;
    glewExperimental = GL_TRUE; // core profile: GLEW must not trust the extension string alone
    const GLenum status = glewInit();
    g_loader = nullptr; // GLEW resolved its pointers; later lookups are not ours to answer
    // The GL 1.1 entry points GLEW leaves to the linker, from the same platform.
    gl::load_gl11(loader ? loader : &glx_get_proc_address);
    // glewInit() is glewContextInit() (the GL entry points) then glxewInit() (GLX's own), and
    // Debian's libGLEW exports only the pair. Without an X display the second step returns
    // GLEW_ERROR_NO_GLX_DISPLAY after the first has succeeded: that is success for GL.
    if (status != GLEW_OK && status != GLEW_ERROR_NO_GLX_DISPLAY)
        throw EnvironmentError(std::string("glewInit failed: ") +
                               reinterpret_cast<const char*>(glewGetErrorString(status)));
    // glewInit can leave GL_INVALID_ENUM behind on core profiles (it asks for GL_EXTENSIONS).
    while (gl::gl11_table.GetError() != GL_NO_ERROR) {
    }
}

GlProc glx_get_proc_address(const char* name)
{
    return real_glx_lookup(reinterpret_cast<const unsigned char*>(name));
}

} // namespace onlab::gl
