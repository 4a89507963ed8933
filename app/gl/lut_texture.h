// The sin*tan tables uploaded as textures: apart from lut/sin_tan_lut.h, so that code without GL
// (the C++ models, the scene parser's fuzz target) includes and links the tables without it.
#pragma once

#include "gl/gl.h"
#include "lut/full_lut.h"
#include "lut/sin_tan_lut.h"

namespace onlab {

// A single-channel float texture, GL_CLAMP_TO_EDGE; by default GL_R32F and GL_LINEAR (D3D10's
// default sampler state, which the chapter's DefaultSampler is taken to be).
gl::Object upload_lut_texture(const SinTanLut& lut, GLenum internal_format = GL_R32F,
                              GLenum filter = GL_LINEAR);
// The full model's table: GL_RGBA32F (or GL_RGBA16F, the LUT study's), GL_LINEAR, clamped.
gl::Object upload_full_lut_texture(const FullLut& lut, GLenum internal_format = GL_RGBA32F);
// The chapter's 3D proposal (the LUT study's): GL_RG16F or GL_RG32F, trilinear, clamped.
gl::Object upload_volume_lut_texture(const VolumeLut& lut, GLenum internal_format = GL_RG16F);
// Bytes a texel of these formats takes: what --report and the LUT study count.
size_t texel_bytes(GLenum internal_format);
const char* format_name(GLenum internal_format);

} // namespace onlab
