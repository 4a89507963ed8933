// Builds the sin*tan lookup tables.
#include "lut/sin_tan_lut.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "brdf/oren_nayar.h"

namespace onlab {

namespace {

// sin(alpha) tan(beta) of two cosines clamped to [0, 1], cos(beta) floored at `floor`.
double sin_tan(double cos_r, double cos_i, double floor)
{
    cos_r = std::clamp(cos_r, 0.0, 1.0);
    cos_i = std::clamp(cos_i, 0.0, 1.0);
    const double cos_b = std::max({cos_r, cos_i, floor});
    const double cos_a = std::min(cos_r, cos_i);
    return brdf::safe_sqrt(1.0 - cos_a * cos_a) * brdf::safe_sqrt(1.0 - cos_b * cos_b) / cos_b;
}

} // namespace

const char* mapping_name(LutMapping m)
{
    switch (m) {
    case LutMapping::sqrt_centred: return "sqrt(1-cos) on [0,1], ends centred (onlab)";
    case LutMapping::cos_centred: return "cos on [0,1], ends centred";
    case LutMapping::chapter_offset: return "cos on [-1,1), texel at its edge (chapter)";
    case LutMapping::chapter_centred: return "cos on [-1,1], texel at its centre";
    }
    return "?";
}

SinTanLut make_lut(LutMapping mapping, int size)
{
    if (mapping == LutMapping::sqrt_centred)
        return make_onlab_lut(size);
    if (mapping == LutMapping::chapter_offset)
        return make_chapter_lut(size);
    SinTanLut lut;
    lut.size = size;
    lut.texels.resize(static_cast<size_t>(size) * size);
    // cos at texel k, and half the smallest positive cos a texel holds (the corner's floor)
    const auto cos_at = [&](int k) {
        return mapping == LutMapping::cos_centred ? double(k) / (size - 1)
                                                  : 2.0 * (k + 0.5) / size - 1.0;
    };
    const double floor = mapping == LutMapping::cos_centred ? 0.5 / (size - 1) : 0.5 / size;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            lut.texels[static_cast<size_t>(y) * size + x] =
                static_cast<float>(sin_tan(cos_at(x), cos_at(y), floor));
    lut.description = std::string(mapping_name(mapping)) + ", " + std::to_string(size) + "^2";
    return lut;
}

SinTanLut make_onlab_lut(int size)
{
    SinTanLut lut;
    lut.size = size;
    lut.texels.resize(static_cast<size_t>(size) * size);
    const double step = 1.0 / (size - 1);
    // cos at the texel next to the corner, halved: keeps the singular corner finite.
    const double corner_floor = 0.5 * (1.0 - (1.0 - step) * (1.0 - step));
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const double u_r = x * step, u_i = y * step; // u = sqrt(1 - cos)
            lut.texels[static_cast<size_t>(y) * size + x] =
                static_cast<float>(sin_tan(1.0 - u_r * u_r, 1.0 - u_i * u_i, corner_floor));
        }
    }
    lut.description = "onlab sin(alpha)tan(beta), u = sqrt(1 - cos) in [0,1]^2, texel k at u = k/" +
                      std::to_string(size - 1) + ", " + std::to_string(size) + "^2 R32F";
    return lut;
}

SinTanLut make_chapter_lut(int size)
{
    SinTanLut lut;
    lut.size = size;
    lut.texels.resize(static_cast<size_t>(size) * size);
    const unsigned LOOKUP_DIMENSION = static_cast<unsigned>(size);
    float* fLookup = lut.texels.data();
    // The chapter's loop, as printed (its comments are its own).
    for (unsigned x = 0; x < LOOKUP_DIMENSION; ++x) {
        for (unsigned y = 0; y < LOOKUP_DIMENSION; ++y) {
            // This following fragment is a direct conversion of
            // the code that appears in the HLSL shader
            float VdotN = static_cast<float>(x) / static_cast<float>(LOOKUP_DIMENSION);
            float LdotN = static_cast<float>(y) / static_cast<float>(LOOKUP_DIMENSION);
            // Convert the 0.0..1.0 ranges to be -1.0..+1.0
            VdotN *= 2.0f;
            VdotN -= 1.0f;
            LdotN *= 2.0f;
            LdotN -= 1.0f;
            float alpha = std::max(acosf(VdotN), acosf(LdotN));
            float beta = std::min(acosf(VdotN), acosf(LdotN));
            fLookup[x + y * LOOKUP_DIMENSION] = sinf(alpha) * tanf(beta);
        }
    }
    lut.description = "chapter sin(alpha)tan(beta), [-1,1), texel x at 2x/" + std::to_string(size) +
                      "-1, " + std::to_string(size) + "^2 R32F";
    return lut;
}

float LutSampler::operator()(float s, float t) const
{
    const int n = lut_.size;
    const auto texel = [&](int x, int y) {
        x = std::clamp(x, 0, n - 1);
        y = std::clamp(y, 0, n - 1);
        return lut_.texels[static_cast<size_t>(y) * n + x];
    };
    // GL 3.3 core, 8.14.2: i0 = floor(u - 1/2), alpha = frac(u - 1/2), u = s * size.
    if (!(std::isfinite(s) && std::isfinite(t)))
        return std::numeric_limits<float>::quiet_NaN();
    // Clamping first keeps the index conversion defined; CLAMP_TO_EDGE gives the same texels.
    const float x = std::clamp(s * n - 0.5f, -1.0f, float(n)),
                y = std::clamp(t * n - 0.5f, -1.0f, float(n));
    const float x0 = std::floor(x), y0 = std::floor(y);
    const float ax = x - x0, ay = y - y0;
    const int i = static_cast<int>(x0), j = static_cast<int>(y0);
    return (1 - ax) * (1 - ay) * texel(i, j) + ax * (1 - ay) * texel(i + 1, j) +
           (1 - ax) * ay * texel(i, j + 1) + ax * ay * texel(i + 1, j + 1);
}

} // namespace onlab
