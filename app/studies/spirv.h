// The compiled size of a sphere shader: SPIR-V instructions after glslang and spirv-opt.
#pragma once

#include <optional>

#include "brdf/models.h"
#include "gl/shader_source.h"
#include "user/user_shader.h"

namespace onlab {

// The SPIR-V instruction count of the sphere shader specialised for `model`, or nothing if
// glslangValidator or spirv-opt is missing. Counts the instructions of the optimised module's
// function bodies (labels excluded).
// With uniform_switch, the chapter's one program (every model, the LUT switch a constant).
// A user model (`user`, its loaded shader): its own program's, the user's file after onlab's text.
std::optional<int> spirv_instruction_count(const ShaderLibrary& library, const Model& model,
                                           bool uniform_switch = false,
                                           const UserShader* user = nullptr);

} // namespace onlab
