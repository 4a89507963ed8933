// The full model's lookup tables (Oren & Nayar 1994, eq. 30 L1 and eq. 39 L2): onlab's one 2D RGBA
// table of the angle-dependent factors, indexed by the two cosines, which on-full+lut and
// on-full-l1+lut sample (glsl/brdf/full_lut.glsl, on_full_lut_terms); and the chapter's proposal,
// a 3D table over (cos_i, cos_r, cos phi), built only for the LUT study (onlab bench --lut-study).
// Their upload as textures: render/lut_texture.h.
#pragma once

#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace onlab {

// Every sigma-dependent factor of eq. 30 and eq. 39 is a scalar per material (a uniform), and every
// angle-dependent one a function of alpha and beta alone, so of (theta_i, theta_r); cos phi
// multiplies them and is arithmetic. Texel (x, y) holds, at u_r = x / (size - 1) and
// u_i = y / (size - 1) with u = sqrt(1 - cos) (the layout of onlab's sin*tan table,
// lut/sin_tan_lut.h):
//   r = cos(beta) sin(alpha) tan(beta)                      the C2 term for cos phi >= 0
//   g = cos(beta) (sin(alpha) - (2 beta / pi)^3) tan(beta)  the C2 term for cos phi < 0
//   b = cos_i (4 alpha beta / pi^2)^2 tan((alpha + beta) / 2)  the C3 term
//   a = (2 beta / pi)^2                                     the L2 term
// A cosine is folded into each tangent, as the arithmetic form folds cos_i, so that the stored
// values stay bounded at grazing, where tan alone goes to infinity and no bilinear filter could
// follow it: cos(beta) tan(beta) = sin(beta), and cos_i tan((alpha + beta)/2) <= 2. The C2 terms
// fold cos(beta) = max(cos_i, cos_r), not cos_i, and the shader multiplies them by
// cos_i / max(cos_i, cos_r) <= 1 (as on-simple does): cos_i tan(beta) would put a kink of slope
// 1/cos(beta) along the diagonal cos_i = cos_r, which bilinear filtering rounds off by ~3e-3 at
// 256^2 and 80 deg; sin(alpha) sin(beta) has none. The C3 term's tan((alpha+beta)/2) =
// (sin_i + sin_r) / (cos_i + cos_r) is symmetric, so cos_i there adds no kink. The corner
// cos_i = cos_r = 0 is 0/0; its denominator is floored at half the cosine of the next texel.
struct FullLut {
    int size = 0;
    std::vector<float> texels; // size * size * 4, RGBA, row y = u_i, column x = u_r
    std::string description;
};
constexpr int kFullLutSize = 256; // the renderer's and eval's: within 2.5e-3 away from grazing
FullLut make_full_lut(int size = kFullLutSize);

// The chapter's proposal: "a low-quality volume texture of 128x128x128 and stored at half-precision
// still requires 4mb". Texel (x, y, z) at u_r = x / (size - 1), u_i = y / (size - 1) and
// cos phi = 2 z / (size - 1) - 1 holds the whole angle-dependent part of each term:
//   r = cos phi C2' cos_i tan(beta) + (1 - |cos phi|) C3' cos_i tan((alpha + beta)/2), with the
//       constants 0.45 and 0.125 in C2' and C3' and the factor sigma^2/(sigma^2 + 0.09) taken out
//   g = 1 - cos phi (2 beta / pi)^2                     (L2's, times cos_i outside)
// Two channels for L1 + L2: L1 alone needs one, the chapter's 4 MiB at 128^3 half.
struct VolumeLut {
    int size = 0;
    std::vector<float> texels; // size^3 * 2, RG, x fastest, then y, then z
    std::string description;
};
VolumeLut make_volume_lut(int size);

// GL_LINEAR with GL_CLAMP_TO_EDGE at (s, t) over the RGBA table, in float: the C++ float path's
// stand-in for texture(u_full_lut, vec2(s, t)).
class FullLutSampler {
  public:
    explicit FullLutSampler(const FullLut& lut) : lut_(lut) {}
    int size() const { return lut_.size; }
    glm::vec4 operator()(float s, float t) const;

  private:
    const FullLut& lut_;
};

// The same trilinear over the 3D table: texture(u_full_lut_3d, vec3(s, t, p)).rg.
class VolumeLutSampler {
  public:
    explicit VolumeLutSampler(const VolumeLut& lut) : lut_(lut) {}
    int size() const { return lut_.size; }
    glm::vec2 operator()(float s, float t, float p) const;

  private:
    const VolumeLut& lut_;
};

} // namespace onlab
