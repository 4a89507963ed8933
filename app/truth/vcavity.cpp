// The estimators of truth/vcavity.h: the domain checks, each query's constants, and the sample
// functions that simulate(), simulate_cavity(), albedo() and sample_slope_angles() hand to the
// chunked run. The tracer is truth/cavity_tracer.*, the random numbers and slopes
// truth/sampling.*, the thread-independent sums truth/chunked_run.h.
#include "truth/vcavity.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/vec3.hpp>

#include "brdf/models.h"
#include "truth/cavity_tracer.h"
#include "truth/chunked_run.h"
#include "truth/sampling.h"

namespace onlab::truth {

using namespace detail;

namespace {

void require(bool ok, const char* name, double value, const char* domain)
{
    if (!ok)
        throw std::invalid_argument(std::string("onlab::truth: ") + name + " = " +
                                    std::to_string(value) + " is outside " + domain);
}

void check_theta(const char* name, double t)
{
    require(t >= 0 && t <= kPi / 2, name, t, "[0, pi/2]");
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
    require(theta_a >= 0 && theta_a < kPi / 2, "theta_a", theta_a, "[0, pi/2)");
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
