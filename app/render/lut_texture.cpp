// The tables' upload as textures.
#include "render/lut_texture.h"

#include <optional>

#include "lut/full_lut.h"
#include "lut/sin_tan_lut.h"

namespace onlab {

GLenum gl_format(TexelFormat f)
{
    switch (f) {
    case TexelFormat::r32f: return GL_R32F;
    case TexelFormat::r16f: return GL_R16F;
    case TexelFormat::rg32f: return GL_RG32F;
    case TexelFormat::rg16f: return GL_RG16F;
    case TexelFormat::rgba32f: return GL_RGBA32F;
    case TexelFormat::rgba16f: return GL_RGBA16F;
    }
    return GL_R32F;
}

namespace {

// The texel format of a GL internal format, if it is one of TexelFormat's.
std::optional<TexelFormat> texel_format(GLenum f)
{
    for (TexelFormat t : {TexelFormat::r32f, TexelFormat::r16f, TexelFormat::rg32f,
                          TexelFormat::rg16f, TexelFormat::rgba32f, TexelFormat::rgba16f})
        if (gl_format(t) == f)
            return t;
    return std::nullopt;
}

} // namespace

const char* format_name(GLenum f)
{
    const std::optional<TexelFormat> t = texel_format(f);
    return t ? format_name(*t) : "?";
}

size_t texel_bytes(GLenum f)
{
    const std::optional<TexelFormat> t = texel_format(f);
    return t ? texel_bytes(*t) : 0;
}

namespace {

void set_sampling(GLenum target, bool nearest)
{
    const GLint filter = nearest ? GL_NEAREST : GL_LINEAR;
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    if (target == GL_TEXTURE_3D)
        glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

// A 2D table of `size`^2 texels of `channels` (GL_RED, GL_RGBA) floats.
gl::Object upload_2d(const TableSpec& spec, GLenum channels, const float* texels)
{
    gl::Object texture = gl::make_texture();
    glBindTexture(GL_TEXTURE_2D, texture.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(gl_format(spec.format)), spec.size, spec.size, 0, channels,
                 GL_FLOAT, texels);
    set_sampling(GL_TEXTURE_2D, spec.nearest);
    glBindTexture(GL_TEXTURE_2D, 0);
    return texture;
}

} // namespace

LutTexture upload_table(const TableSpec& spec)
{
    LutTexture out{{}, GL_TEXTURE_2D, {}};
    switch (spec.kind) {
    case TableSpec::Kind::sin_tan: {
        const SinTanLut lut = make_lut(spec.mapping, spec.size);
        out.texture = upload_2d(spec, GL_RED, lut.texels.data());
        out.description = lut.description;
        break;
    }
    case TableSpec::Kind::full: {
        const FullLut lut = make_full_lut(spec.size);
        out.texture = upload_2d(spec, GL_RGBA, lut.texels.data());
        out.description = lut.description;
        break;
    }
    case TableSpec::Kind::volume: {
        const VolumeLut lut = make_volume_lut(spec.size);
        out.target = GL_TEXTURE_3D;
        out.texture = gl::make_texture();
        glBindTexture(GL_TEXTURE_3D, out.texture.get());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexImage3D(GL_TEXTURE_3D, 0, GLint(gl_format(spec.format)), lut.size, lut.size, lut.size,
                     0, GL_RG, GL_FLOAT, lut.texels.data());
        set_sampling(GL_TEXTURE_3D, spec.nearest);
        glBindTexture(GL_TEXTURE_3D, 0);
        out.description = lut.description;
        break;
    }
    }
    gl::check_error(("uploading the lookup texture '" + out.description + "'").c_str());
    return out;
}

} // namespace onlab
