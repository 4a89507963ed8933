// Builds the full model's tables and samples them as GL_LINEAR does.
#include "lut/full_lut.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/numbers.h"
#include "brdf/oren_nayar.h"

namespace onlab {

namespace {

// The angle-dependent factors of eq. 30 and eq. 39 at texel coordinates u = sqrt(1 - cos): C2's
// with cos(beta) folded into tan(beta), C3's with cos_i folded into tan((alpha + beta)/2) (see
// FullLut), and cos_i / cos(beta), which the 3D table folds in and the 2D one leaves to arithmetic.
// `floor` bounds the denominators below.
struct Factors {
    double c2_plus, c2_minus, c3, l2, cos_i_over_cos_b;
};

Factors factors(double u_r, double u_i, double floor)
{
    const double cos_r = 1.0 - u_r * u_r, cos_i = 1.0 - u_i * u_i;
    const double sin_r = u_r * std::sqrt(std::max(2.0 - u_r * u_r, 0.0)),
                 sin_i = u_i * std::sqrt(std::max(2.0 - u_i * u_i, 0.0));
    const double theta_r = std::atan2(sin_r, cos_r), theta_i = std::atan2(sin_i, cos_i);
    const double alpha = std::max(theta_i, theta_r), beta = std::min(theta_i, theta_r);
    const double sin_a = std::max(sin_i, sin_r), sin_b = std::min(sin_i, sin_r);
    const double cos_b = std::max(cos_i, cos_r);
    // tan((a+b)/2) = (sin a + sin b) / (cos a + cos b), symmetric in the two directions
    const double cos_i_tan_half = cos_i * (sin_i + sin_r) / std::max(cos_i + cos_r, floor);
    const double two_b_pi = 2.0 * beta / kPi, four_ab = 4.0 * alpha * beta / (kPi * kPi);
    return {sin_a * sin_b, (sin_a - two_b_pi * two_b_pi * two_b_pi) * sin_b,
            four_ab * four_ab * cos_i_tan_half, two_b_pi * two_b_pi,
            cos_i / std::max(cos_b, floor)};
}

// Half the cosine of the texel next to u = 1: keeps the corner cos_i = cos_r = 0 finite.
double corner_floor(int size)
{
    const double step = 1.0 / (size - 1);
    return 0.5 * (1.0 - (1.0 - step) * (1.0 - step));
}

// GL 3.3 core, 8.14.2 along one axis: i0 = floor(u - 1/2), weight = frac(u - 1/2), u = s * size;
// clamping first keeps the index conversion defined, and CLAMP_TO_EDGE gives the same texels.
struct Axis {
    int i0, i1;
    float w;
};

Axis axis(float s, int n)
{
    const float x = std::clamp(s * n - 0.5f, -1.0f, float(n));
    const float x0 = std::floor(x);
    const int i = static_cast<int>(x0);
    return {std::clamp(i, 0, n - 1), std::clamp(i + 1, 0, n - 1), x - x0};
}

} // namespace

FullLut make_full_lut(int size)
{
    FullLut lut;
    lut.size = size;
    lut.texels.resize(static_cast<size_t>(size) * size * 4);
    const double step = 1.0 / (size - 1), floor = corner_floor(size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const Factors f = factors(x * step, y * step, floor);
            float* t = &lut.texels[(static_cast<size_t>(y) * size + x) * 4];
            t[0] = float(f.c2_plus), t[1] = float(f.c2_minus), t[2] = float(f.c3),
            t[3] = float(f.l2);
        }
    }
    lut.description = "onlab full-model factors (C2+, C2-, C3, L2), cos folded in, u = sqrt(1 - "
                      "cos) in [0,1]^2, texel k at u = k/" +
                      std::to_string(size - 1) + ", " + std::to_string(size) + "^2 RGBA";
    return lut;
}

VolumeLut make_volume_lut(int size)
{
    VolumeLut lut;
    lut.size = size;
    const size_t n = static_cast<size_t>(size);
    lut.texels.resize(n * n * n * 2);
    const double step = 1.0 / (size - 1), floor = corner_floor(size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const Factors f = factors(x * step, y * step, floor);
            for (int z = 0; z < size; ++z) {
                const double cos_phi = 2.0 * z * step - 1.0;
                const double c2 = (cos_phi >= 0.0 ? f.c2_plus : f.c2_minus) * f.cos_i_over_cos_b;
                float* t = &lut.texels[((z * n + y) * n + x) * 2];
                t[0] = float(0.45 * cos_phi * c2 + 0.125 * (1.0 - std::abs(cos_phi)) * f.c3);
                t[1] = float(1.0 - cos_phi * f.l2);
            }
        }
    }
    lut.description = "chapter's proposal: L1 and L2 angle terms over (u_r, u_i, cos phi), u = "
                      "sqrt(1 - cos), " +
                      std::to_string(size) + "^3 RG";
    return lut;
}

glm::vec4 FullLutSampler::operator()(float s, float t) const
{
    if (!(std::isfinite(s) && std::isfinite(t)))
        return glm::vec4(std::numeric_limits<float>::quiet_NaN());
    const int n = lut_.size;
    const Axis ax = axis(s, n), ay = axis(t, n);
    const auto texel = [&](int x, int y) {
        const float* p = &lut_.texels[(static_cast<size_t>(y) * n + x) * 4];
        return glm::vec4(p[0], p[1], p[2], p[3]);
    };
    // The same weights and order as LutSampler, channel by channel.
    return (1 - ax.w) * (1 - ay.w) * texel(ax.i0, ay.i0) + ax.w * (1 - ay.w) * texel(ax.i1, ay.i0) +
           (1 - ax.w) * ay.w * texel(ax.i0, ay.i1) + ax.w * ay.w * texel(ax.i1, ay.i1);
}

glm::vec2 VolumeLutSampler::operator()(float s, float t, float p) const
{
    if (!(std::isfinite(s) && std::isfinite(t) && std::isfinite(p)))
        return glm::vec2(std::numeric_limits<float>::quiet_NaN());
    const size_t n = static_cast<size_t>(lut_.size);
    const Axis ax = axis(s, lut_.size), ay = axis(t, lut_.size), az = axis(p, lut_.size);
    const auto texel = [&](int x, int y, int z) {
        const float* q = &lut_.texels[((z * n + y) * n + x) * 2];
        return glm::vec2(q[0], q[1]);
    };
    const auto plane = [&](int z) {
        return (1 - ax.w) * (1 - ay.w) * texel(ax.i0, ay.i0, z) +
               ax.w * (1 - ay.w) * texel(ax.i1, ay.i0, z) +
               (1 - ax.w) * ay.w * texel(ax.i0, ay.i1, z) + ax.w * ay.w * texel(ax.i1, ay.i1, z);
    };
    return (1 - az.w) * plane(az.i0) + az.w * plane(az.i1);
}

} // namespace onlab
