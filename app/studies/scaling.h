// `onlab bench --scaling`: frame time against resolution and against sphere count.
#pragma once

#include <string>
#include <utility>

#include "gl/shader_source.h"
#include "platform/headless.h"
#include "render/renderer.h"

namespace onlab {

// Frame time against resolution (320x180 to 3840x2160, 24 spheres) and against sphere count
// (24 to 6144 at the same screen coverage, 1280x720) for lambert, on-simple and on-full, models
// interleaved. Returns {"markdown", "json"}.
std::pair<std::string, std::string> run_scaling(const platform::HeadlessContext& context,
                                                const ShaderLibrary& library, int frames,
                                                int samples,
                                                Geometry geometry = Geometry::impostor);

} // namespace onlab
