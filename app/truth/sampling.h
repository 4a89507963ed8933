// The simulation's random numbers and the draws it makes from them: a portable, splittable
// generator (one per sample), cosine-weighted directions, and the slope angle theta_a of a cavity
// under either reading of the paper's slope density. Internal to truth/.
#pragma once

#include <cmath>
#include <cstdint>

#include "base/numbers.h"
#include "truth/vcavity.h"

namespace onlab::truth::detail {

// Steele, Lea & Flood 2014, "Fast splittable pseudorandom number generators": the finaliser that
// turns (seed, row, sample) into independent-looking generator states.
inline std::uint64_t splitmix64(std::uint64_t& state)
{
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// Blackman & Vigna 2018, xoshiro256**: the same sequence on every standard library (unlike the
// std distributions), and seeded through splitmix64 as its authors recommend (never all zero).
// One generator per sample, cheap beside the sample it seeds (docs/truth-measurements.md gives the
// cost): a sample's numbers then do not depend on how many its predecessors drew, so runs that
// differ only in max_bounces differ only in the samples that reached the smaller cap, and their
// difference measures the cap's bias.
class Rng {
  public:
    Rng(std::uint64_t seed, std::uint64_t row, std::uint64_t sample)
    {
        std::uint64_t k = seed;
        k = splitmix64(k) ^ row;
        k = splitmix64(k) ^ sample;
        std::uint64_t state = splitmix64(k);
        for (std::uint64_t& w : s_)
            w = splitmix64(state);
    }

    std::uint64_t next()
    {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    // [0, 1) from the top 53 bits: every value a multiple of 2^-53, exactly representable.
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }
    // (0, 1]: for logarithms.
    double uniform_open0() { return 1.0 - uniform(); }

  private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t s_[4];
};

// A point of the unit disk, uniform, by rejection (acceptance pi/4): cheaper than a sin and a cos.
// Its (x, y) with z = sqrt(1 - x^2 - y^2) is a cosine-weighted direction (Malley's method).
struct DiskPoint {
    double x, y, z;
};
inline DiskPoint cosine_direction(Rng& rng)
{
    for (;;) {
        const double x = 2 * rng.uniform() - 1, y = 2 * rng.uniform() - 1;
        const double rr = x * x + y * y;
        if (rr < 1)
            return {x, y, std::sqrt(1 - rr)}; // rr < 1: the root is of a positive number
    }
}

struct Slope {
    double s, c; // sin and cos of theta_a, theta_a in [0, pi/2)
};

// Rejection samplers whose acceptance never falls below ~0.5 at any sigma (so sigma = 1e6 runs as
// fast as sigma = 0.3). For the density g(theta) on [0, pi/2) and a proposal h, the acceptance is
// int g / sup(g / h); the two proposals of each density trade places where they are equal:
//  solid_angle, g = e sin: Rayleigh theta e / sigma^2 accepted with sin(theta)/theta has
//    acceptance Z / sigma^2, the proposal sin(theta) accepted with e has Z, Z = int e sin: the
//    switch is at sigma = 1, where Z = 0.53.
//  angle, g = e: the folded normal accepted below pi/2 has acceptance Z / (sigma sqrt(pi/2)),
//    uniform on [0, pi/2) accepted with e has Z / (pi/2): the switch is at sigma = sqrt(pi/2),
//    where the acceptance is erf(sqrt(pi)/2) = 0.79.
enum class SlopeMethod { flat, rayleigh, sine, folded_normal, uniform };

class SlopeSampler {
  public:
    SlopeSampler(SlopeDensity density, double sigma);
    Slope operator()(Rng& rng) const;

  private:
    double sigma_;
    SlopeMethod method_;
};

} // namespace onlab::truth::detail
