// The LUT study's second part: the full model (on-full) three ways, measured side by side in one
// run: arithmetic, onlab's one 2D RGBA table (on-full+lut) and the chapter's 3D proposal, at
// several sizes and formats (memory, error away from and at grazing, frame time).
#pragma once

#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "gl/shader_source.h"
#include "platform/headless.h"

namespace onlab {

// Returns {a markdown section headed "## The full model through a table", its json}. Progress on
// stderr.
std::pair<std::string, nlohmann::ordered_json>
run_full_lut_study(const platform::HeadlessContext& context, const ShaderLibrary& library,
                   int frames);

} // namespace onlab
