// onlab's LUT study: table size, texel format, domain, texel centring and filtering, each with
// its error, memory and time, against the exact trig-free on-simple (onlab bench --lut-study).
#pragma once

#include <filesystem>
#include <string>
#include <utility>

#include "gl/shader_source.h"
#include "platform/headless.h"

namespace onlab {

// The study's shader variant `name` (cos_centred, cos_signed, volume): a directory of files that
// replace glsl/'s at the same paths (a ShaderLibrary overlay), from app/studies/lut_study/ in the
// source tree or share/onlab/lut-study/ where installed.
std::filesystem::path lut_study_shaders(const std::string& name);

// Returns {markdown, json}. Progress on stderr.
std::pair<std::string, std::string> run_lut_study(const platform::HeadlessContext& context,
                                                  const ShaderLibrary& library, int frames);

} // namespace onlab
