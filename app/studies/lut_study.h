// onlab's LUT study: table size, texel format, domain, texel centring and filtering, each with
// its error, memory and time, against the exact trig-free on-simple (onlab bench --lut-study).
#pragma once

#include <string>
#include <utility>

#include "gl/shader_source.h"
#include "platform/headless.h"

namespace onlab {

// Returns {markdown, json}. Progress on stderr.
std::pair<std::string, std::string> run_lut_study(const platform::HeadlessContext& context,
                                                  const ShaderLibrary& library, int frames);

} // namespace onlab
