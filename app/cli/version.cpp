// onlab --version.
#include "cli/version.h"

#include <cstdio>
#include <exception>

#include "gl/shader_source.h"
#include "platform/headless.h"
#include "scene/scene_file.h"
#include "studies/error_budget.h"

namespace onlab {

int run_version()
{
    std::printf("onlab %s\n  glsl: %s\n  scenes: %s\n  error table: %s\n", ONLAB_VERSION,
                default_glsl_dir().c_str(), default_scenes_dir().c_str(),
                default_error_table().c_str());
    for (platform::HeadlessPlatform p :
         {platform::HeadlessPlatform::osmesa, platform::HeadlessPlatform::egl}) {
        try {
            platform::HeadlessContext context(p);
            std::printf("  %s\n", context.description().c_str());
        } catch (const std::exception& e) {
            std::printf("  %s: unavailable: %s\n", platform::platform_name(p), e.what());
        }
    }
    return 0;
}

} // namespace onlab
