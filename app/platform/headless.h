// The headless platforms: an OpenGL 3.3 core context with GLEW loaded, from OSMesa (Debian 12's
// default) or EGL surfaceless (today's Mesa, and GPUs). The renderer draws into its own
// framebuffer object; this only makes a context current.
#pragma once

#include <memory>
#include <string>

namespace onlab::platform {

enum class HeadlessPlatform { osmesa, egl };

// "osmesa" or "egl"; throws UsageError naming anything else ("'vulkan': expected osmesa or
// egl"): the caller adds where it came from (the command line's --platform, or $ONLAB_PLATFORM).
HeadlessPlatform parse_platform(const std::string& name);
const char* platform_name(HeadlessPlatform p);
// ONLAB_PLATFORM from the environment if set (how the tests run the GL suites on both), else
// OSMesa.
HeadlessPlatform default_platform();

class HeadlessContext {
  public:
    // Throws EnvironmentError if the platform is missing from this build or cannot give a 3.3
    // core context.
    explicit HeadlessContext(HeadlessPlatform platform = default_platform());
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    HeadlessPlatform platform() const { return platform_; }
    std::string description() const; // "OSMesa: GL_RENDERER, OpenGL GL_VERSION" (or "EGL: ...")

    // A backend: owns its context and makes it current on construction.
    struct Backend {
        virtual ~Backend() = default;
    };

  private:
    HeadlessPlatform platform_;
    std::unique_ptr<Backend> backend_;
};

// Each backend's own file (osmesa_context.cpp, egl_context.cpp); they throw EnvironmentError
// when the platform was not built in.
std::unique_ptr<HeadlessContext::Backend> make_osmesa_backend();
std::unique_ptr<HeadlessContext::Backend> make_egl_backend();

} // namespace onlab::platform
