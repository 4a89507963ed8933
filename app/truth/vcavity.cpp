// The V-cavity Monte Carlo: slope sampling, the ray tracer in a cavity's cross-section, seeding
// and the chunked, thread-count-independent accumulation.
//
// Geometry. A cavity of slope theta_a (s = sin, c = cos) and azimuth phi_a is traced in its
// cross-section, the plane of the slope direction d = (cos phi_a, sin phi_a, 0) and the macro
// normal z: the cavity is infinitely long, so where a ray meets a facet depends only on its
// direction's projection (w_u, w_z) = (w.d, w.z). The facets have length 1: facet A runs from the
// rim (-c, 0) down to the apex (0, -s) with normal n_A = (s, c) (the facet at (theta_a, phi_a)),
// facet B is its mirror image u -> -u (the facet at phi_a + pi). A point on a facet is its distance
// r from the apex, r in [0, 1]. A hit on B is traced as a hit on A with the u components of every
// direction negated, so all formulas below are written for facet A alone.
#include "truth/vcavity.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include <glm/vec3.hpp>

#include "brdf/models.h"

namespace onlab::truth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = kPi / 2;

// ---- Random numbers: portable and splittable -----------------------------------------------

// Steele, Lea & Flood 2014, "Fast splittable pseudorandom number generators": the finaliser that
// turns (seed, row, sample) into independent-looking generator states.
std::uint64_t splitmix64(std::uint64_t& state)
{
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// Blackman & Vigna 2018, xoshiro256**: the same sequence on every standard library (unlike the
// std distributions), and seeded through splitmix64 as its authors recommend (never all zero).
// One generator per sample (about 10 ns of a sample's 100-300): a sample's numbers then do not
// depend on how many its predecessors drew, so runs that differ only in max_bounces differ only
// in the samples that reached the smaller cap, and their difference measures the cap's bias.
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
DiskPoint cosine_direction(Rng& rng)
{
    for (;;) {
        const double x = 2 * rng.uniform() - 1, y = 2 * rng.uniform() - 1;
        const double rr = x * x + y * y;
        if (rr < 1)
            return {x, y, std::sqrt(1 - rr)}; // rr < 1: the root is of a positive number
    }
}

// ---- Slope sampling --------------------------------------------------------------------------

struct Slope {
    double s, c; // sin and cos of theta_a, theta_a in [0, pi/2)
};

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
    SlopeSampler(SlopeDensity density, double sigma) : sigma_(sigma)
    {
        if (sigma == 0)
            method_ = SlopeMethod::flat;
        else if (density == SlopeDensity::solid_angle)
            method_ = sigma <= 1 ? SlopeMethod::rayleigh : SlopeMethod::sine;
        else
            method_ =
                sigma <= std::sqrt(kHalfPi) ? SlopeMethod::folded_normal : SlopeMethod::uniform;
    }

    Slope operator()(Rng& rng) const
    {
        for (;;) {
            switch (method_) {
            case SlopeMethod::flat: return {0, 1};
            case SlopeMethod::rayleigh: {
                const double t = sigma_ * std::sqrt(-2 * std::log(rng.uniform_open0()));
                if (t < kHalfPi && rng.uniform() < sinc(t))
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
                const double n = std::sqrt(-2 * std::log(rng.uniform_open0())) *
                                 std::cos(2 * kPi * rng.uniform());
                const double t = sigma_ * std::abs(n);
                if (t < kHalfPi)
                    return {std::sin(t), std::cos(t)};
                break;
            }
            case SlopeMethod::uniform: {
                const double t = kHalfPi * rng.uniform();
                if (rng.uniform() < gauss(t, sigma_))
                    return {std::sin(t), std::cos(t)};
                break;
            }
            }
        }
    }

  private:
    double sigma_;
    SlopeMethod method_;
};

// ---- The tracer in the cross-section ---------------------------------------------------------

struct Cavity {
    double s, c;   // slope
    double dx, dy; // slope direction d
};

// A ray from the direction w (unit, w_z >= 0) crossing the opening at the fraction xi of its
// width (0 at the rim of A, 1 at the rim of B) meets the facet A if xi < (n_A.w)+ / ((n_A.w)+ +
// (n_B.w)+): the opening splits in proportion to the facets' visible projections. `sign` is -1
// where the hit is on B (mirrored to A). ok is false only for a ray lying in the macro plane along
// the groove (both n.w <= 0), which meets no facet: a set of measure zero.
struct Entry {
    double r, sign;
    bool ok;
};

Entry enter(const Cavity& k, double w_u, double w_z, double xi)
{
    const double na = k.s * w_u + k.c * w_z, nb = k.c * w_z - k.s * w_u;
    const double a = std::max(na, 0.0), b = std::max(nb, 0.0);
    if (!(a > 0) && !(b > 0))
        return {0, 1, false};
    const bool on_a = xi * b < (1 - xi) * a; // implies a > 0; its negation with 1 - xi > 0, b > 0
    const double n = on_a ? na : nb, x = on_a ? xi : 1 - xi;
    // The entry at u0 = c (2x - 1) meets A where 1 - r = (u0 + c) w_z / (n_A.w); r >= 0 holds
    // exactly (x is below the split), the clamp only catches rounding at the split itself.
    const double r = std::clamp(1 - 2 * x * k.c * w_z / n, 0.0, 1.0);
    return {r, on_a ? 1.0 : -1.0, true};
}

// n_A.l where the point r of facet A sees the light (l_u, l_z), else 0. The ray from the point
// reaches the macro plane at u = -c r + s (1 - r) l_u / l_z; it is not blocked by B if that is <= c
// (it cannot leave past A's own rim while n_A.l > 0). Multiplied out: no division by l_z.
double lit_cosine(const Cavity& k, double r, double l_u, double l_z)
{
    const double nl = k.s * l_u + k.c * l_z;
    if (!(nl > 0))
        return 0;
    return k.s * (1 - r) * l_u <= k.c * (1 + r) * l_z ? nl : 0;
}

// A cosine-weighted bounce from the point r of A: true with r set to the point of B it hits (then
// traced as A, mirrored), false if it leaves through the opening. With the apex O, the point P and
// the hit Q, the triangle's angles are gamma = pi - 2 theta_a at O and psi at P (between the ray
// and the facet towards O); the law of sines gives |OQ| = r sin(psi) / sin(gamma + psi), a hit if
// sin(gamma + psi) > 0 and |OQ| <= 1. With the direction x along the facet (towards O) and z along
// n_A, sin(gamma + psi) is proportional to 2 s c x + (s^2 - c^2) z.
bool bounce(const Cavity& k, double& r, Rng& rng)
{
    const DiskPoint w = cosine_direction(rng);
    const double d = 2 * k.s * k.c * w.x + (k.s - k.c) * (k.s + k.c) * w.z;
    if (!(d > r * w.z))
        return false;
    r = r * w.z / d;
    return true;
}

// What a path may do: the limit of inter-reflections and whether reaching it counts as capped.
struct BounceLimit {
    std::uint32_t count;
    bool is_cap;
};

// Below rho = 1 a path stops once what it could still add is below this: every later term is at
// most rho/pi rho^k, so after k bounces at most rho^(k+1) / (1 - rho) / pi remains. 1e-12 is far
// below any standard error these estimates reach (>= 1e-7 at 1e10 samples).
constexpr double kRemainderBound = 1e-12;

BounceLimit bounce_limit(double rho, std::uint32_t max_bounces)
{
    if (rho <= 0)
        return {0, false};
    if (rho >= 1)
        return {max_bounces, true};
    // rho^(k+1) / (1 - rho) < bound  <=>  k + 1 > log(bound (1 - rho)) / log(rho)
    const double k = std::ceil(std::log(kRemainderBound * (1 - rho)) / std::log(rho));
    if (k >= double(max_bounces))
        return {max_bounces, true};
    return {std::uint32_t(std::max(k, 0.0)), false};
}

// One sample of the view ray's radiance, Lr/E0: the first direct term, the first two (the
// paper's L1 + L2 count two bounces), and the sum over all bounces.
struct Sample {
    double one, two, all;
    bool capped;
};

// The light (l_u, l_z), the view (v_u, v_z) projected for one cavity.
Sample trace_view(const Cavity& k, double l_u, double l_z, double v_u, double v_z, double rho,
                  const BounceLimit& limit, Rng& rng)
{
    const double xi = rng.uniform();
    if (k.s == 0) {
        // The flat surface: nothing to shadow, mask or hit; the general path agrees but divides
        // by v_z, which is 0 at grazing view.
        const double one = rho / kPi * std::max(l_z, 0.0);
        return {one, one, one, false};
    }
    const Entry e = enter(k, v_u, v_z, xi);
    if (!e.ok)
        return {0, 0, 0, false};
    double r = e.r, lu = e.sign * l_u;
    const double one = rho / kPi * lit_cosine(k, r, lu, l_z);
    double two = one, all = one, throughput = 1;
    for (std::uint32_t b = 0; b < limit.count; ++b) {
        if (!bounce(k, r, rng))
            return {one, two, all, false};
        lu = -lu; // on the other facet
        throughput *= rho;
        all += throughput * rho / kPi * lit_cosine(k, r, lu, l_z);
        if (b == 0)
            two = all;
    }
    return {one, two, all, limit.is_cap};
}

// One sample of the light's flux leaving the cavity (per unit flux in): reflected once and then
// out (one), at most twice (two), or after any number of reflections (all).
Sample trace_light(const Cavity& k, double l_u, double l_z, double rho, const BounceLimit& limit,
                   Rng& rng)
{
    const double xi = rng.uniform();
    if (k.s == 0)
        return {rho, rho, rho, false};
    const Entry e = enter(k, l_u, l_z, xi);
    if (!e.ok)
        return {0, 0, 0, false};
    double r = e.r, throughput = rho;
    // The first reflection is not one of the limit's inter-reflections, so that rho = 0 (none)
    // still reflects (nothing).
    if (!bounce(k, r, rng))
        return {rho, rho, rho, false};
    for (std::uint32_t b = 0; b < limit.count; ++b) {
        throughput *= rho;
        if (!bounce(k, r, rng))
            return {0, b == 0 ? throughput : 0, throughput, false};
    }
    return {0, 0, 0, limit.is_cap};
}

Cavity make_cavity(const Slope& sl, double phi_a)
{
    return {sl.s, sl.c, std::cos(phi_a), std::sin(phi_a)};
}

Cavity sample_cavity(const SlopeSampler& slope, Rng& rng)
{
    const Slope sl = slope(rng);
    return make_cavity(sl, 2 * kPi * rng.uniform());
}

double along(const Cavity& k, const glm::dvec3& w) { return w.x * k.dx + w.y * k.dy; }

// ---- Statistics ------------------------------------------------------------------------------

// Welford 1962 per sample, Chan, Golub & LeVeque 1979 to merge: constant samples give their value
// and a zero variance exactly (sigma = 0), and no sum of squares cancels.
struct Stat {
    std::uint64_t n = 0;
    double mean = 0, m2 = 0;

    void add(double x)
    {
        ++n;
        const double d = x - mean;
        mean += d / double(n);
        m2 += d * (x - mean);
    }

    void merge(const Stat& o)
    {
        if (o.n == 0)
            return;
        const std::uint64_t total = n + o.n;
        const double d = o.mean - mean;
        mean += d * (double(o.n) / double(total));
        m2 += o.m2 + d * d * (double(n) * double(o.n) / double(total));
        n = total;
    }

    double standard_error() const
    {
        // n >= 2 is checked up front; m2 >= 0 in exact arithmetic, the max guards rounding.
        return std::sqrt(std::max(m2, 0.0) / double(n - 1) / double(n));
    }
};

struct ChunkStats {
    Stat one, two, all;
    std::uint64_t capped = 0;
};

// Runs `sample(row, rng) -> Sample` opt.samples times per row, in chunks of kChunkSamples shared
// among the threads, and merges each row's chunks in chunk order: the bits depend on the inputs and
// the chunk size, not on the threads.
template <typename SampleFn>
std::vector<ChunkStats> run(std::size_t rows, const Options& opt, const SampleFn& sample)
{
    const std::uint64_t chunks = (opt.samples + kChunkSamples - 1) / kChunkSamples;
    const std::size_t tasks = rows * std::size_t(chunks);
    std::vector<ChunkStats> per_chunk(tasks);
    std::atomic<std::size_t> next{0};
    std::size_t done = 0;
    std::mutex progress_mutex;
    std::exception_ptr error;
    std::atomic<bool> failed{false};

    const auto work = [&] {
        try {
            for (std::size_t t; !failed && (t = next.fetch_add(1)) < tasks;) {
                const std::size_t row = t / chunks;
                const std::uint64_t chunk = t % chunks;
                const std::uint64_t count =
                    std::min(kChunkSamples, opt.samples - chunk * kChunkSamples);
                ChunkStats& cs = per_chunk[t];
                for (std::uint64_t i = 0; i < count; ++i) {
                    Rng rng(opt.seed, row, chunk * kChunkSamples + i);
                    const Sample s = sample(row, rng);
                    cs.one.add(s.one);
                    cs.two.add(s.two);
                    cs.all.add(s.all);
                    cs.capped += s.capped;
                }
                if (opt.progress) {
                    const std::lock_guard<std::mutex> lock(progress_mutex);
                    opt.progress(++done, tasks);
                }
            }
        } catch (...) {
            const std::lock_guard<std::mutex> lock(progress_mutex);
            if (!error)
                error = std::current_exception();
            failed = true;
        }
    };

    unsigned threads = opt.threads ? opt.threads : std::thread::hardware_concurrency();
    threads = unsigned(std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(tasks, 1)));
    if (threads == 1) {
        work();
    } else {
        std::vector<std::thread> pool;
        for (unsigned i = 0; i < threads; ++i)
            pool.emplace_back(work);
        for (std::thread& th : pool)
            th.join();
    }
    if (error)
        std::rethrow_exception(error);

    std::vector<ChunkStats> per_row(rows);
    for (std::size_t row = 0; row < rows; ++row)
        for (std::uint64_t chunk = 0; chunk < chunks; ++chunk) {
            const ChunkStats& cs = per_chunk[row * chunks + chunk];
            per_row[row].one.merge(cs.one);
            per_row[row].two.merge(cs.two);
            per_row[row].all.merge(cs.all);
            per_row[row].capped += cs.capped;
        }
    return per_row;
}

// ---- Domain checks ---------------------------------------------------------------------------

void require(bool ok, const char* name, double value, const char* domain)
{
    if (!ok)
        throw std::invalid_argument(std::string("onlab::truth: ") + name + " = " +
                                    std::to_string(value) + " is outside " + domain);
}

void check_theta(const char* name, double t)
{
    require(t >= 0 && t <= kHalfPi, name, t, "[0, pi/2]");
}
void check_sigma(double s) { require(s >= 0 && std::isfinite(s), "sigma", s, "[0, inf)"); }
void check_rho(double r) { require(r >= 0 && r <= 1, "rho", r, "[0, 1]"); }

void check_options(const Options& opt)
{
    require(opt.samples >= 2, "samples", double(opt.samples),
            "[2, inf) (a standard error needs 2)");
    require(opt.max_bounces >= 1, "max_bounces", double(opt.max_bounces), "[1, inf)");
}

void check_query(const Query& q)
{
    check_theta("theta_i", q.theta_i);
    check_theta("theta_r", q.theta_r);
    require(std::isfinite(q.phi), "phi", q.phi, "the finite numbers");
    check_sigma(q.sigma);
    check_rho(q.rho);
}

Result to_result(const ChunkStats& s)
{
    return {s.one.mean, s.one.standard_error(), s.two.mean, s.two.standard_error(),
            s.all.mean, s.all.standard_error(), s.one.n,    s.capped};
}

// A query's directions and constants, computed once per row.
struct Prepared {
    glm::dvec3 l, v;
    double rho;
    BounceLimit limit;
    SlopeSampler slope;
};

Prepared prepare(const Query& q, const Options& opt)
{
    return {light_direction(q.theta_i), view_direction(q.theta_r, q.phi), q.rho,
            bounce_limit(q.rho, opt.max_bounces), SlopeSampler(opt.density, q.sigma)};
}

} // namespace

std::vector<Result> simulate(const std::vector<Query>& queries, const Options& opt)
{
    check_options(opt);
    std::vector<Prepared> rows;
    rows.reserve(queries.size());
    for (const Query& q : queries) {
        check_query(q);
        rows.push_back(prepare(q, opt));
    }
    const auto stats = run(rows.size(), opt, [&](std::size_t row, Rng& rng) {
        const Prepared& p = rows[row];
        const Cavity k = sample_cavity(p.slope, rng);
        return trace_view(k, along(k, p.l), p.l.z, along(k, p.v), p.v.z, p.rho, p.limit, rng);
    });
    std::vector<Result> out;
    out.reserve(stats.size());
    for (const ChunkStats& s : stats)
        out.push_back(to_result(s));
    return out;
}

Result simulate(const Query& q, const Options& opt) { return simulate(std::vector{q}, opt)[0]; }

Result simulate_cavity(double theta_a, double phi_a, const Query& q, const Options& opt)
{
    check_options(opt);
    check_query(q);
    require(theta_a >= 0 && theta_a < kHalfPi, "theta_a", theta_a, "[0, pi/2)");
    require(std::isfinite(phi_a), "phi_a", phi_a, "the finite numbers");
    const Prepared p = prepare(q, opt);
    const Cavity k = make_cavity({std::sin(theta_a), std::cos(theta_a)}, phi_a);
    const auto stats = run(1, opt, [&](std::size_t, Rng& rng) {
        return trace_view(k, along(k, p.l), p.l.z, along(k, p.v), p.v.z, p.rho, p.limit, rng);
    });
    return to_result(stats[0]);
}

std::vector<AlbedoResult> albedo(const std::vector<AlbedoQuery>& queries, const Options& opt,
                                 AlbedoEstimator estimator)
{
    check_options(opt);
    std::vector<Prepared> rows;
    rows.reserve(queries.size());
    for (const AlbedoQuery& q : queries) {
        check_theta("theta_i", q.theta_i);
        check_sigma(q.sigma);
        check_rho(q.rho);
        rows.push_back(prepare({q.theta_i, 0, 0, q.sigma, q.rho}, opt));
    }
    const auto view_sample = [&](std::size_t row, Rng& rng) {
        const Prepared& p = rows[row];
        const Cavity k = sample_cavity(p.slope, rng);
        const DiskPoint v = cosine_direction(rng);
        Sample s =
            trace_view(k, along(k, p.l), p.l.z, v.x * k.dx + v.y * k.dy, v.z, p.rho, p.limit, rng);
        // pi Lr / (E0 cos theta_i) with v of density cos(theta_r) / pi. cos(theta_i) > 0 for every
        // double theta_i <= pi/2 (cos of the double nearest pi/2 is 6e-17); the guard is for the
        // reader, and the limit at grazing light is not what this estimator can resolve anyway.
        const double scale = p.l.z > 0 ? kPi / p.l.z : 0.0;
        s.one *= scale;
        s.two *= scale;
        s.all *= scale;
        return s;
    };
    const auto light_sample = [&](std::size_t row, Rng& rng) {
        const Prepared& p = rows[row];
        const Cavity k = sample_cavity(p.slope, rng);
        return trace_light(k, along(k, p.l), p.l.z, p.rho, p.limit, rng);
    };
    const auto stats = estimator == AlbedoEstimator::view_sampling
                           ? run(rows.size(), opt, view_sample)
                           : run(rows.size(), opt, light_sample);
    std::vector<AlbedoResult> out;
    out.reserve(stats.size());
    for (const ChunkStats& s : stats) {
        const Result r = to_result(s);
        out.push_back({r.truth_1bounce, r.stderr_1bounce, r.truth_2bounce, r.stderr_2bounce,
                       r.truth_all, r.stderr_all, r.samples, r.capped});
    }
    return out;
}

std::vector<double> sample_slope_angles(SlopeDensity density, double sigma, std::size_t n,
                                        std::uint64_t seed)
{
    if (!(sigma >= 0) || !std::isfinite(sigma))
        throw std::invalid_argument("sample_slope_angles: sigma must be finite and >= 0");
    const SlopeSampler slope(density, sigma);
    std::vector<double> angles(n);
    for (std::size_t i = 0; i < n; ++i) {
        Rng rng(seed, 0, i);
        const Slope sl = slope(rng);
        angles[i] = std::atan2(sl.s, sl.c);
    }
    return angles;
}

} // namespace onlab::truth
