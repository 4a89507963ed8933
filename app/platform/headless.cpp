// Choosing the headless platform.
#include "platform/headless.h"

#include <cstdlib>

#include "base/errors.h"
#include "base/parse.h"
#include "gl/gl.h"

namespace onlab::platform {

HeadlessPlatform parse_platform(const std::string& name)
{
    if (name == "osmesa")
        return HeadlessPlatform::osmesa;
    if (name == "egl")
        return HeadlessPlatform::egl;
    throw UsageError("'" + printable(name) + "': expected osmesa or egl");
}

const char* platform_name(HeadlessPlatform p)
{
    return p == HeadlessPlatform::egl ? "EGL" : "OSMesa";
}

HeadlessPlatform default_platform()
{
    const char* env = std::getenv("ONLAB_PLATFORM");
    return env && *env ? for_option("ONLAB_PLATFORM", [&] { return parse_platform(env); })
                       : HeadlessPlatform::osmesa;
}

HeadlessContext::HeadlessContext(HeadlessPlatform platform) : platform_(platform)
{
    backend_ = platform == HeadlessPlatform::egl ? make_egl_backend() : make_osmesa_backend();
}

HeadlessContext::~HeadlessContext() = default;

std::string HeadlessContext::description() const
{
    return std::string(platform_name(platform_)) + ": " + gl::renderer_string() + ", OpenGL " +
           gl::version_string();
}

} // namespace onlab::platform
