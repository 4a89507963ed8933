// The full model's tables (lut/full_lut.h): texels against the paper's formulas written with
// trigonometry (an independent form), the samplers against GL_LINEAR's definition, and the C++
// float path of on-full+lut against the double on-full over the dense grid.
#include <doctest/doctest.h>

#include <cmath>

#include "base/numbers.h"
#include "brdf/angle_grid.h"
#include "brdf/error_units.h"
#include "brdf/models.h"
#include "lut/lut_models.h"

using namespace onlab;

namespace {

// Eq. 30's and eq. 39's angle factors at (theta_i, theta_r) with tan, as the paper writes them.
struct PaperFactors {
    double c2_plus, c2_minus, c3, l2;
};

PaperFactors paper_factors(double theta_i, double theta_r)
{
    const double a = std::max(theta_i, theta_r), b = std::min(theta_i, theta_r);
    const double ci = std::cos(theta_i), cb = std::cos(b), k = 2 * b / kPi;
    return {cb * std::sin(a) * std::tan(b), cb * (std::sin(a) - k * k * k) * std::tan(b),
            ci * std::pow(4 * a * b / (kPi * kPi), 2) * std::tan((a + b) / 2), k * k};
}

// theta at texel k of a table of `size`, u = sqrt(1 - cos) = k / (size - 1).
double theta_at(int k, int size)
{
    const double u = double(k) / (size - 1);
    return std::acos(1 - u * u);
}

} // namespace

TEST_SUITE("full_lut")
{
    TEST_CASE("the RGBA table's texels are the paper's factors away from the corner")
    {
        const FullLut lut = make_full_lut(64);
        REQUIRE(lut.texels.size() == 64u * 64 * 4);
        double worst = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const float* t = &lut.texels[(y * 64 + x) * 4];
                for (int c = 0; c < 4; ++c) {
                    CHECK(std::isfinite(t[c]));
                    CHECK(t[c] >= (c == 1 ? -1.0f : 0.0f)); // C2-'s factor may go below 0
                    CHECK(t[c] <= 2.0f); // bounded: cos_i folded into the tangents
                }
                if (x == 63 && y == 63)
                    continue; // the 0/0 corner, floored
                const PaperFactors p = paper_factors(theta_at(y, 64), theta_at(x, 64));
                const double want[4] = {p.c2_plus, p.c2_minus, p.c3, p.l2};
                for (int c = 0; c < 4; ++c)
                    worst = std::max(worst, std::abs(t[c] - want[c]));
            }
        MESSAGE("max |texel - paper| = " << worst);
        CHECK(worst < 1e-5); // float rounding; tan at 90 deg times its cosine is taken as its limit
    }

    TEST_CASE("the samplers return texels at texel centres and blend linearly between")
    {
        const FullLut lut = make_full_lut(8);
        const FullLutSampler s(lut);
        const auto texel = [&](int x, int y, int c) { return lut.texels[(y * 8 + x) * 4 + c]; };
        CHECK(s((2 + 0.5f) / 8, (5 + 0.5f) / 8)[2] == texel(2, 5, 2));
        CHECK(s(3.0f / 8, (5 + 0.5f) / 8)[0] ==
              doctest::Approx(0.5 * (texel(2, 5, 0) + texel(3, 5, 0))).epsilon(1e-6));
        CHECK(s(-1.0f, 2.0f)[1] == texel(0, 7, 1)); // clamped to the edge
        CHECK(std::isnan(s(NAN, 0.5f)[0]));
        const VolumeLut v = make_volume_lut(4);
        REQUIRE(v.texels.size() == 4u * 4 * 4 * 2);
        const VolumeLutSampler vs(v);
        const auto vt = [&](int x, int y, int z, int c) {
            return v.texels[((z * 4 + y) * 4 + x) * 2 + c];
        };
        CHECK(vs(1.5f / 4, 2.5f / 4, 0.5f / 4)[1] == vt(1, 2, 0, 1));
        CHECK(vs(1.5f / 4, 2.5f / 4, 1.0f / 4)[0] ==
              doctest::Approx(0.5 * (vt(1, 2, 0, 0) + vt(1, 2, 1, 0))).epsilon(1e-6));
    }

    TEST_CASE("the 3D table's texels are L1's and L2's angle parts at their cos phi")
    {
        // The paper's factors at texel (x = 5, y = 3) of a 9^3 table, written with tan here.
        const VolumeLut v = make_volume_lut(9);
        const double theta_i = theta_at(3, 9), theta_r = theta_at(5, 9);
        const PaperFactors p = paper_factors(theta_i, theta_r);
        const double cos_i = std::cos(theta_i), cos_r = std::cos(theta_r);
        for (int z = 0; z < 9; ++z) {
            const double cos_phi = 2.0 * z / 8 - 1;
            const float* a = &v.texels[((z * 9 + 3) * 9 + 5) * 2]; // x = 5 (u_r), y = 3 (u_i)
            const double c2 =
                (cos_phi >= 0 ? p.c2_plus : p.c2_minus) * cos_i / std::max(cos_i, cos_r);
            CHECK(a[0] ==
                  doctest::Approx(0.45 * cos_phi * c2 + 0.125 * (1 - std::abs(cos_phi)) * p.c3)
                      .epsilon(1e-5));
            CHECK(a[1] == doctest::Approx(1 - cos_phi * p.l2).epsilon(1e-5));
        }
    }

    TEST_CASE("on-full+lut's C++ float path at 256^2 is within 2.5e-3 of on-full away from grazing")
    {
        const FullLut lut = make_full_lut(256);
        const LutTables tables{nullptr, nullptr, &lut};
        for (const char* name : {"on-full+lut", "on-full-l1+lut"}) {
            const Model m = parse_model(name);
            CAPTURE(name);
            double away = 0, grazing = 0;
            int bad = 0;
            for (const Angles& a : dense_angle_grid()) {
                const glm::dvec3 l = light_direction(a.theta_i),
                                 v = view_direction(a.theta_r, a.phi);
                const float f = evaluate(m, glm::vec3(0, 0, 1), glm::vec3(l), glm::vec3(v),
                                         float(a.sigma), float(a.rho), tables);
                const double d = evaluate(Model{m.id}, {0, 0, 1}, l, v, a.sigma, a.rho);
                bad += !std::isfinite(f) || f < 0;
                double& worst = near_grazing(a) ? grazing : away;
                worst = std::max(worst, error_units(f, d, a.rho));
            }
            MESSAGE(m.name() << ": max error away from grazing " << away << ", at grazing "
                             << grazing);
            CHECK(bad == 0);
            CHECK(away <= 2.5e-3);
            CHECK(grazing <= 0.5);
        }
    }
}
