// The ray tracer in one V-cavity's cross-section: a view path (the radiance it sees) and a light
// path (the flux that leaves), with the bounce limit that ends them. Internal to truth/.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

#include "truth/sampling.h"

namespace onlab::truth::detail {

// A cavity: its slope theta_a (s = sin, c = cos) and the direction d = (cos phi_a, sin phi_a, 0)
// its slope faces, the axis of the cross-section it is traced in.
struct Cavity {
    double s, c;   // slope
    double dx, dy; // slope direction d
};

inline Cavity make_cavity(const Slope& sl, double phi_a)
{
    return {sl.s, sl.c, std::cos(phi_a), std::sin(phi_a)};
}

// A slope from `slope`, then an azimuth uniform on [0, 2 pi).
inline Cavity sample_cavity(const SlopeSampler& slope, Rng& rng)
{
    const Slope sl = slope(rng);
    return make_cavity(sl, 2 * kPi * rng.uniform());
}

// A direction's component along the cross-section's axis d.
inline double along(const Cavity& k, const glm::dvec3& w) { return w.x * k.dx + w.y * k.dy; }

// What a path may do: the limit of inter-reflections and whether reaching it counts as capped.
struct BounceLimit {
    std::uint32_t count;
    bool is_cap;
};

// rho = 1: max_bounces, and reaching it is capped; below 1, the bounces after which what a path
// could still add is negligible (kRemainderBound in cavity_tracer.cpp), if fewer.
BounceLimit bounce_limit(double rho, std::uint32_t max_bounces);

// One sample of a path: the first direct term, the first two (the paper's L1 + L2 count two
// bounces), and the sum over all bounces; capped if the limit stopped it.
struct Sample {
    double one, two, all;
    bool capped;
};

// The view ray's radiance, Lr/E0, for the light (l_u, l_z) and the view (v_u, v_z) projected
// onto the cavity's cross-section (along() and the z components).
Sample trace_view(const Cavity& k, double l_u, double l_z, double v_u, double v_z, double rho,
                  const BounceLimit& limit, Rng& rng);

// The light's flux leaving the cavity, per unit flux in: reflected once and then out (one), at
// most twice (two), or after any number of reflections (all).
Sample trace_light(const Cavity& k, double l_u, double l_z, double rho, const BounceLimit& limit,
                   Rng& rng);

} // namespace onlab::truth::detail
