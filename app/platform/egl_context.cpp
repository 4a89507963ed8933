// EGL backend: the only file that includes EGL. A surfaceless context
// (EGL_MESA_platform_surfaceless, or the first EGL device where that is missing, as on a GPU's
// driver); GLEW routed to eglGetProcAddress as it is to OSMesa's.
#include "platform/headless.h"

#include "base/errors.h"

#ifdef ONLAB_HAVE_EGL

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

#include "base/format.h"
#include "gl/gl.h"
#include "gl/glew_routing.h"
#include "platform/keep_loaded.h"

namespace onlab::platform {

namespace {

std::string egl_error() { return format_text("0x%04x", eglGetError()); }

EGLDisplay open_display()
{
    const auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_display == nullptr)
        throw EnvironmentError("EGL has no eglGetPlatformDisplayEXT");
    EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY)
        return display;
    // No Mesa surfaceless platform (a GPU vendor's EGL): the first device.
    // GCOVR_EXCL_START: out of the coverage stage's count, since no test machine gets here: its
    // EGL is Mesa's, which always has the surfaceless platform.
    const auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT device = nullptr;
    EGLint count = 0;
    if (query_devices && query_devices(1, &device, &count) && count > 0)
        display = get_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    if (display == EGL_NO_DISPLAY)
        throw EnvironmentError("EGL: neither the surfaceless platform nor a device display (" +
                               egl_error() + ")");
    return display;
    // GCOVR_EXCL_STOP
}

class EglBackend : public HeadlessContext::Backend {
  public:
    EglBackend()
    {
        display_ = open_display();
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display_, &major, &minor))
            throw EnvironmentError("eglInitialize failed (" + egl_error() + ")");
        keep_loaded_libraries(); // the driver eglTerminate unloads, in sanitizer builds only
        try {
            if (!eglBindAPI(EGL_OPENGL_API))
                throw EnvironmentError("EGL cannot bind the OpenGL API (" + egl_error() + ")");
            // Without a surface no config is needed (EGL_KHR_no_config_context, which Mesa's
            // surfaceless platform has, and offers no configs otherwise); a device display may
            // want one.
            const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
            EGLConfig config = EGL_NO_CONFIG_KHR;
            EGLint configs = 0;
            if (!eglChooseConfig(display_, config_attribs, &config, 1, &configs) || configs < 1)
                config = EGL_NO_CONFIG_KHR;
            const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                              3,
                                              EGL_CONTEXT_MINOR_VERSION,
                                              3,
                                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                              EGL_NONE};
            context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
            if (context_ == EGL_NO_CONTEXT)
                throw EnvironmentError("EGL could not create an OpenGL 3.3 core context (" +
                                       egl_error() + ")");
            // Surfaceless (EGL_KHR_surfaceless_context): the renderer draws into its own FBO.
            if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
                throw EnvironmentError("eglMakeCurrent without a surface failed (" + egl_error() +
                                       ")");
            gl::init_glew(reinterpret_cast<gl::ProcLoader>(&eglGetProcAddress));
            if (!GLEW_VERSION_3_3)
                throw EnvironmentError("EGL gave OpenGL " + gl::version_string() +
                                       "; onlab needs 3.3 core");
        } catch (...) {
            release();
            throw;
        }
    }
    ~EglBackend() override { release(); }

  private:
    void release()
    {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_ != EGL_NO_CONTEXT)
            eglDestroyContext(display_, context_);
        context_ = EGL_NO_CONTEXT;
        eglTerminate(display_);
    }
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

} // namespace

std::unique_ptr<HeadlessContext::Backend> make_egl_backend()
{
    return std::make_unique<EglBackend>();
}

} // namespace onlab::platform

#else

namespace onlab::platform {

std::unique_ptr<HeadlessContext::Backend> make_egl_backend()
{
    throw EnvironmentError("this onlab was built without EGL (install libegl-dev and rebuild)");
}

} // namespace onlab::platform

#endif
