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

} // namespace onlab
