// OSMesa backend: the only file that includes GL/osmesa.h.
#include <GL/glew.h>
// glew.h undefines GLAPI at its end; osmesa.h declares its functions with it.
#ifndef GLAPI
#define GLAPI extern
#endif
#include <GL/osmesa.h>

#include <vector>

#include "base/errors.h"
#include "gl/gl.h"
#include "gl/glew_routing.h"
#include "platform/headless.h"

namespace onlab::platform {

namespace {

class OsmesaBackend : public HeadlessContext::Backend {
  public:
    OsmesaBackend()
    {
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               0,
                               OSMESA_PROFILE,
                               OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               3,
                               OSMESA_CONTEXT_MINOR_VERSION,
                               3,
                               0};
        context_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (context_ == nullptr)
            throw EnvironmentError("OSMesa could not create an OpenGL 3.3 core context");
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 4, 4)) {
            OSMesaDestroyContext(context_);
            throw EnvironmentError("OSMesaMakeCurrent failed");
        }
        try {
            gl::init_glew(reinterpret_cast<gl::ProcLoader>(&OSMesaGetProcAddress));
            if (!GLEW_VERSION_3_3)
                throw EnvironmentError("OSMesa gave OpenGL " + gl::version_string() +
                                       "; onlab needs 3.3 core");
        } catch (...) {
            OSMesaDestroyContext(context_);
            throw;
        }
    }
    ~OsmesaBackend() override
    {
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context_);
    }

  private:
    OSMesaContext context_ = nullptr;
    // OSMesa needs a colour buffer to make a context current; nothing is drawn into it.
    std::vector<unsigned char> buffer_ = std::vector<unsigned char>(4 * 4 * 4);
};

} // namespace

std::unique_ptr<HeadlessContext::Backend> make_osmesa_backend()
{
    return std::make_unique<OsmesaBackend>();
}

} // namespace onlab::platform
