// A Monte Carlo simulation of the surface that Oren & Nayar 1994 (sec. 3-4) model: the "ground
// truth" that their closed forms approximate, with single-bounce and all-bounce values.
//
// The surface: long symmetric V-cavities, each two planar Lambertian facets of albedo rho with the
// same slope theta_a and opposite azimuths (phi_a, phi_a + pi); phi_a uniform on [0, 2 pi); theta_a
// Gaussian of standard deviation sigma (radians) on [0, pi/2), read as one of two densities
// (SlopeDensity). Each cavity counts by its area on the macro-surface: one sample is a view ray
// that crosses the macro plane at a uniform position of a cavity's opening, so the mean over
// samples is the radiance of the macro-surface patch.
//
// Every value is Lr/E0 in 1/sr (E0: the light's irradiance on a surface perpendicular to it), the
// convention of onlab::evaluate(): f_r * cos(theta_i), so sigma = 0 gives rho/pi * cos(theta_i).
//
// Deterministic: the same queries, samples, seed, density and max_bounces give bit-identical
// results on any number of threads. Every sample has its own generator, keyed by (seed, row,
// sample index); samples are summed in chunks of kChunkSamples, shared among the threads, and the
// chunks' statistics merged in chunk order. A query's result therefore depends on its row in the
// vector (rows with equal inputs get independent noise); simulate() of a single query is row 0.
//
// Domain (std::invalid_argument outside it; the caller validates user input): theta_i, theta_r in
// [0, pi/2], phi finite, sigma >= 0 and finite, rho in [0, 1], samples >= 2 (a standard error
// needs two). Grazing directions, the normal, sigma = 0 and sigma = 1e6 all give finite values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace onlab::truth {

// The two readings of the paper's slope distribution. solid_angle is the paper's integral,
// L_r = int int P(theta_a) L_rp sin(theta_a) dphi_a dtheta_a with P = c exp(-theta_a^2 / 2
// sigma^2): density of theta_a proportional to exp(-theta^2 / 2 sigma^2) sin(theta). angle drops
// the sin: density proportional to exp(-theta^2 / 2 sigma^2). Both on [0, pi/2).
enum class SlopeDensity { solid_angle, angle };

// One direction pair, the CSV columns of `onlab eval`: l in the xz-plane, v at azimuth phi from it
// (onlab::light_direction, onlab::view_direction).
struct Query {
    double theta_i, theta_r, phi, sigma, rho;
};

// Inter-reflections a path may make at most when rho = 1 (below 1 a path also stops once rho^k
// leaves less than 1e-12 to add, see kRemainderBound in truth/cavity_tracer.cpp). Only cavities
// close to a closed slot (theta_a -> pi/2, which both densities allow) keep a path that long: a
// path needs ~1/cos(theta_a) bounces to leave from near the rim and ~1/cos^2 from near the apex.
// Every sample has its own generator, so raising the cap changes only the samples that reached it:
// where `capped` is 0 the result is bit-identical under any larger cap (no cap bias at all), and
// where it is not, rerunning with a larger cap measures the bias (tests/truth/test_vcavity.cpp
// checks both). 2^20 leaves the bias well below the standard error everywhere but the exact
// normal view, where the all-bounce value does not settle at any cap: the figures at several caps
// are in docs/truth-measurements.md.
constexpr std::uint32_t kDefaultMaxBounces = 1u << 20;

// The chunks fix the order of the sums: changing the size changes the results' last bits.
constexpr std::uint64_t kChunkSamples = 1u << 14;

struct Options {
    std::uint64_t samples = 1'000'000; // per query
    std::uint64_t seed = 1;
    SlopeDensity density = SlopeDensity::solid_angle;
    unsigned threads = 0;                           // 0: std::thread::hardware_concurrency()
    std::uint32_t max_bounces = kDefaultMaxBounces; // >= 1
    // Called after each chunk with (chunks done, chunks in all), from the worker threads, one call
    // at a time. Empty: no progress.
    std::function<void(std::size_t, std::size_t)> progress;
};

// The estimates: mean over the samples and its standard error (sample standard deviation /
// sqrt(samples)). 1bounce is the first direct term only (light -> facet -> viewer, with masking
// and shadowing), the counterpart of the paper's L1 (on-full-l1); 2bounce adds light reflected
// once more inside the cavity, the paper's L1 + L2 (on-full: L2 is its two-bounce term); all adds
// every inter-reflection.
struct Result {
    double truth_1bounce, stderr_1bounce;
    double truth_2bounce, stderr_2bounce;
    double truth_all, stderr_all;
    std::uint64_t samples;
    std::uint64_t capped; // paths stopped by max_bounces
};

Result simulate(const Query& q, const Options& opt);
// All rows at once, the chunks of every row shared among the threads (a table of many rows keeps
// every core busy even when each row has few chunks).
std::vector<Result> simulate(const std::vector<Query>& queries, const Options& opt);

// One fixed cavity (theta_a in [0, pi/2), phi_a finite; q.sigma is not used): the same ray tracer
// without the slope and azimuth sampling, for checking the geometry against closed forms.
Result simulate_cavity(double theta_a, double phi_a, const Query& q, const Options& opt);

// Directional albedo of the simulated surface for light at theta_i: the reflected fraction of the
// incident flux, 1-bounce (light reflected once), 2-bounce (at most twice) and all-bounce.
struct AlbedoQuery {
    double theta_i, sigma, rho;
};

enum class AlbedoEstimator {
    // The viewer cosine-weighted over the hemisphere, albedo = pi * E[Lr/E0] / cos(theta_i): the
    // same tracer as simulate(), so rho = 1 giving 1 checks its shadowing and inter-reflection.
    // Its variance grows like 1 / cos(theta_i) towards grazing light.
    view_sampling,
    // The light's rays followed out of the cavity, albedo = E[flux leaving]: the reverse paths,
    // no division by cos(theta_i). Equal to view_sampling by reciprocity, so the two check each
    // other (with rho = 1 its all-bounce value is 1 - capped / samples by construction).
    light_tracing,
};

struct AlbedoResult {
    double albedo_1bounce, stderr_1bounce;
    double albedo_2bounce, stderr_2bounce;
    double albedo_all, stderr_all;
    std::uint64_t samples;
    std::uint64_t capped;
};

std::vector<AlbedoResult> albedo(const std::vector<AlbedoQuery>& queries, const Options& opt,
                                 AlbedoEstimator estimator = AlbedoEstimator::view_sampling);

// The slope angles theta_a the simulation draws for sigma, n of them (seeded like the samples of
// row 0): for checking the samplers against their densities.
std::vector<double> sample_slope_angles(SlopeDensity density, double sigma, std::size_t n,
                                        std::uint64_t seed = 1);

} // namespace onlab::truth
