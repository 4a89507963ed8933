// The sin(alpha)*tan(beta) lookup tables of the simplified model's LUT mode: onlab's own and the
// chapter's (their upload as textures: render/lut_texture.h). Sampled by glsl/brdf/oren_nayar.glsl
// (on_simple_lut) and glsl/brdf/chapter.glsl (chapter_simple_switch).
#pragma once

#include <string>
#include <vector>

namespace onlab {

struct SinTanLut {
    int size = 0;
    std::vector<float> texels; // size*size, row y = cos_i (N.L) axis, column x = cos_r (N.V) axis
    std::string description;   // for image metadata
};

// onlab's table: the visible domain cos in [0, 1] for both directions, indexed by
// u = sqrt(1 - cos) rather than by cos: sin = u sqrt(2 - u^2) is smooth in u, whereas sqrt(1 -
// cos^2) has an infinite slope at cos = 1 that bilinear filtering in cos gets badly wrong near the
// normal. Texel k holds the value at u = k / (size - 1), so both ends of the domain fall on texel
// centres and nothing outside is ever interpolated (sampled at (u (size - 1) + 0.5) / size, clamped
// to the edge). The corner cos_r = cos_i = 0 is singular (tan(pi/2)); cos(beta) is floored at half
// the cosine of the texel next to it, which keeps it finite; callers multiply it by cos_i, 0 there.
SinTanLut make_onlab_lut(int size);

// The layouts of onlab's LUT study (onlab bench --lut-study). The product's GLSL samples onlab's
// (glsl/brdf/sin_tan_coords.glsl); the study's own files sample the others
// (app/studies/lut_study/).
enum class LutMapping {
    sqrt_centred = 0,    // onlab's: u = sqrt(1 - cos) on [0, 1], ends on texel centres
    cos_centred = 1,     // cos on [0, 1], ends on texel centres
    chapter_offset = 2,  // the chapter's: cos on [-1, 1), texel x at 2x/size - 1 (half a texel off)
    chapter_centred = 3, // cos on [-1, 1], texel x at its centre, 2(x + 0.5)/size - 1
};
const char* mapping_name(LutMapping m);
SinTanLut make_lut(LutMapping mapping, int size);

// CreateSinTanLookupTexture of the chapter, reproduced: 512^2 by default, texel x holding
// VdotN = 2x/512 - 1 (so [-1, 1) with no texel at +1), computed in float with acosf/sinf/tanf.
// Sampled at (VdotN + 1)/2, which is half a texel off the values' positions.
SinTanLut make_chapter_lut(int size = 512);

// What GL_LINEAR with GL_CLAMP_TO_EDGE returns at texture coordinates (s, t), in float: the
// C++ float path's stand-in for texture(lut, vec2(s, t)).r.
class LutSampler {
  public:
    explicit LutSampler(const SinTanLut& lut) : lut_(lut) {}
    int size() const { return lut_.size; }
    float operator()(float s, float t) const;

  private:
    const SinTanLut& lut_;
};

} // namespace onlab
