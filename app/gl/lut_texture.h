// The sin*tan tables uploaded as textures: apart from lut/sin_tan_lut.h, so that code without GL
// (the C++ models, the scene parser's fuzz target) includes and links the tables without it.
#pragma once

#include "lut/sin_tan_lut.h"
#include "gl/gl.h"

namespace onlab {

// A single-channel float texture, GL_CLAMP_TO_EDGE; by default GL_R32F and GL_LINEAR (D3D10's
// default sampler state, which the chapter's DefaultSampler is taken to be).
gl::Object upload_lut_texture(const SinTanLut& lut, GLenum internal_format = GL_R32F,
                              GLenum filter = GL_LINEAR);

} // namespace onlab
