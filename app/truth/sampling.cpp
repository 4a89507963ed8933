// The slope samplers: the draw of theta_a by rejection from the proposal that suits sigma.
#include "truth/sampling.h"

namespace onlab::truth::detail {

namespace {

// sin(x) / x, exact at 0 (a Rayleigh draw of u = 1 gives theta = 0): the series' next term,
// x^4 / 120, is below 2^-53 for x < 1e-4.
double sinc(double x) { return x < 1e-4 ? 1 - x * x / 6 : std::sin(x) / x; }

// exp(-theta^2 / 2 sigma^2) written as (theta / sigma)^2: sigma^2 overflows past 1e154, and
// theta / sigma only underflows to 0, which is the limit.
double gauss(double theta, double sigma)
{
    const double t = theta / sigma;
    return std::exp(-0.5 * t * t);
}

} // namespace

SlopeSampler::SlopeSampler(SlopeDensity density, double sigma) : sigma_(sigma)
{
    if (sigma == 0)
        method_ = SlopeMethod::flat;
    else if (density == SlopeDensity::solid_angle)
        method_ = sigma <= 1 ? SlopeMethod::rayleigh : SlopeMethod::sine;
    else
        method_ = sigma <= std::sqrt(kPi / 2) ? SlopeMethod::folded_normal : SlopeMethod::uniform;
}

Slope SlopeSampler::operator()(Rng& rng) const
{
    for (;;) {
        switch (method_) {
        case SlopeMethod::flat: return {0, 1};
        case SlopeMethod::rayleigh: {
            const double t = sigma_ * std::sqrt(-2 * std::log(rng.uniform_open0()));
            if (t < kPi / 2 && rng.uniform() < sinc(t))
                return {std::sin(t), std::cos(t)};
            break;
        }
        case SlopeMethod::sine: {
            // cos(theta) uniform on (0, 1] has density sin(theta); sin from 1 - c^2 =
            // u (2 - u) without the cancellation of 1 - c*c near the normal.
            const double u = rng.uniform();
            const double c = 1 - u, s = std::sqrt(u * (2 - u));
            if (rng.uniform() < gauss(std::atan2(s, c), sigma_))
                return {s, c};
            break;
        }
        case SlopeMethod::folded_normal: {
            // Box-Muller, one of the pair (the other would need a second accept anyway).
            const double n =
                std::sqrt(-2 * std::log(rng.uniform_open0())) * std::cos(2 * kPi * rng.uniform());
            const double t = sigma_ * std::abs(n);
            if (t < kPi / 2)
                return {std::sin(t), std::cos(t)};
            break;
        }
        case SlopeMethod::uniform: {
            const double t = kPi / 2 * rng.uniform();
            if (rng.uniform() < gauss(t, sigma_))
                return {std::sin(t), std::cos(t)};
            break;
        }
        }
    }
}

} // namespace onlab::truth::detail
