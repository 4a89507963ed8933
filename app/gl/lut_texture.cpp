// The tables' upload as textures.
#include "gl/lut_texture.h"

namespace onlab {

gl::Object upload_lut_texture(const SinTanLut& lut, GLenum internal_format, GLenum filter)
{
    gl::Object texture = gl::make_texture();
    glBindTexture(GL_TEXTURE_2D, texture.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), lut.size, lut.size, 0, GL_RED, GL_FLOAT,
                 lut.texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    gl::check_error("uploading the sin*tan lookup texture");
    return texture;
}

namespace {

void set_linear_clamped(GLenum target)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

} // namespace

gl::Object upload_full_lut_texture(const FullLut& lut, GLenum internal_format)
{
    gl::Object texture = gl::make_texture();
    glBindTexture(GL_TEXTURE_2D, texture.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), lut.size, lut.size, 0, GL_RGBA, GL_FLOAT,
                 lut.texels.data());
    set_linear_clamped(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 0);
    gl::check_error("uploading the full model's lookup texture");
    return texture;
}

gl::Object upload_volume_lut_texture(const VolumeLut& lut, GLenum internal_format)
{
    gl::Object texture = gl::make_texture();
    glBindTexture(GL_TEXTURE_3D, texture.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage3D(GL_TEXTURE_3D, 0, GLint(internal_format), lut.size, lut.size, lut.size, 0, GL_RG,
                 GL_FLOAT, lut.texels.data());
    set_linear_clamped(GL_TEXTURE_3D);
    glBindTexture(GL_TEXTURE_3D, 0);
    gl::check_error("uploading the 3D lookup texture");
    return texture;
}

size_t texel_bytes(GLenum f)
{
    switch (f) {
    case GL_R16F: return 2;
    case GL_R32F:
    case GL_RG16F: return 4;
    case GL_RG32F:
    case GL_RGBA16F: return 8;
    case GL_RGBA32F: return 16;
    default: return 0;
    }
}

const char* format_name(GLenum f)
{
    switch (f) {
    case GL_R16F: return "R16F";
    case GL_R32F: return "R32F";
    case GL_RG16F: return "RG16F";
    case GL_RG32F: return "RG32F";
    case GL_RGBA16F: return "RGBA16F";
    case GL_RGBA32F: return "RGBA32F";
    default: return "?";
    }
}

} // namespace onlab
