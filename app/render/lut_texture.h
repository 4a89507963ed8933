// The lookup tables uploaded as textures, where the renderer and the evaluator sample them: apart
// from lut/, so that code without GL (the C++ models, the scene parser's fuzz target) includes and
// links the tables without it.
#pragma once

#include <string>

#include "gl/gl.h"
#include "scene/frame_plan.h"

namespace onlab {

GLenum gl_format(TexelFormat format);
// For --report: RGBA16F and RGBA32F are the colour targets' formats too.
const char* format_name(GLenum internal_format);
size_t texel_bytes(GLenum internal_format);

// A table on the GPU: its texture, the target it binds to and what lut/ called it.
struct LutTexture {
    gl::Object texture;
    GLenum target;
    std::string description;
};

// The table `spec` names, built by lut/ and uploaded in its format and filter, clamped to the
// edge: a sin*tan table single-channel, the full model's RGBA, the chapter's 3D proposal RG.
LutTexture upload_table(const TableSpec& spec);

} // namespace onlab
