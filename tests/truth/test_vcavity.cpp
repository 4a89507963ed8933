// The V-cavity Monte Carlo against what it cannot fake: Lambert at sigma = 0, reciprocity, a
// lossless furnace, the Torrance-Sparrow / Oren-Nayar masking-shadowing closed form for one cavity
// (the ray geometry without the statistics), the 1/sqrt(N) law, determinism, what the bounce cap
// changes, and the paper's retro-reflection.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "base/format.h"
#include "base/numbers.h"
#include "brdf/models.h"
#include "support.h"
#include "truth/vcavity.h"

using namespace onlab;
using truth::AlbedoEstimator;
using truth::Options;
using truth::Query;
using truth::SlopeDensity;

namespace {

// The numbers of one CSV line of onlab's output.
std::vector<double> csv_values(const std::string& line)
{
    std::vector<double> values;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');)
        values.push_back(std::stod(field));
    return values;
}
double deg(double d) { return d * kPi / 180; }

Options options(std::uint64_t samples, std::uint64_t seed = 7)
{
    Options o;
    o.samples = samples;
    o.seed = seed;
    o.threads = 2;
    return o;
}

// Four standard errors: a correct estimate lies outside with probability 6e-5 per check.
constexpr double kSigmas = 4;

// The single-bounce radiance of one V-cavity, Lr/E0, from the projected-area formula of
// Torrance & Sparrow 1967 / Oren & Nayar 1994 (sec. 3): each facet f (unit normal n_f, macro
// normal z) is seen over the fraction (n_f.v) / (2 (n_f.z)(z.v)) of the cavity's opening, and of
// that the part G_f = min(1, 2 (n_f.z)(z.v) / (n_f.v), 2 (n_f.z)(z.l) / (n_f.l)) is both unmasked
// and lit, with radiance rho/pi (n_f.l).
double cavity_closed_form(double theta_a, double phi_a, const glm::dvec3& l, const glm::dvec3& v,
                          double rho)
{
    const glm::dvec3 z(0, 0, 1);
    double sum = 0;
    for (double az : {phi_a, phi_a + kPi}) {
        const glm::dvec3 n(std::sin(theta_a) * std::cos(az), std::sin(theta_a) * std::sin(az),
                           std::cos(theta_a));
        const double nl = glm::dot(n, l), nv = glm::dot(n, v), nz = glm::dot(n, z);
        if (nl <= 0 || nv <= 0)
            continue;
        const double g =
            std::min({1.0, 2 * nz * glm::dot(z, v) / nv, 2 * nz * glm::dot(z, l) / nl});
        sum += rho / kPi * nl * nv / (2 * nz * glm::dot(z, v)) * std::max(g, 0.0);
    }
    return sum;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_bits(const truth::Result& a, const truth::Result& b)
{
    return same_bits(a.truth_1bounce, b.truth_1bounce) &&
           same_bits(a.stderr_1bounce, b.stderr_1bounce) &&
           same_bits(a.truth_2bounce, b.truth_2bounce) && same_bits(a.truth_all, b.truth_all) &&
           same_bits(a.stderr_all, b.stderr_all) && a.capped == b.capped;
}

} // namespace

TEST_SUITE("truth")
{
    TEST_CASE("sigma = 0 is Lambert exactly, sigma = 1e-3 within the standard errors")
    {
        for (SlopeDensity d : {SlopeDensity::solid_angle, SlopeDensity::angle}) {
            Options o = options(20000);
            o.density = d;
            const std::vector<Query> flat = {{deg(30), deg(50), 1.0, 0, 0.8},
                                             {deg(70), 0, 0, 0, 1},
                                             {kPi / 2, kPi / 2, 0, 0, 1}, // grazing both ways
                                             {0, kPi / 2, 2.0, 0, 0.5}};
            const auto r = truth::simulate(flat, o);
            for (std::size_t i = 0; i < flat.size(); ++i) {
                CAPTURE(i);
                const double lambert = flat[i].rho / kPi * std::cos(flat[i].theta_i);
                // Every sample is the flat facet's rho/pi cos(theta_i): the mean is that value.
                CHECK(r[i].truth_1bounce == lambert);
                CHECK(r[i].truth_all == lambert);
                CHECK(r[i].stderr_1bounce == 0);
                CHECK(r[i].stderr_all == 0);
            }

            o.samples = 200000;
            const Query q{deg(40), deg(65), 0.5, 1e-3, 0.9};
            const truth::Result s = truth::simulate(q, o);
            const double lambert = q.rho / kPi * std::cos(q.theta_i);
            CAPTURE(s.truth_1bounce);
            CAPTURE(s.stderr_1bounce);
            REQUIRE(s.stderr_1bounce > 0); // the facets do tilt
            // The model's own departure from Lambert is O(sigma^2) = 1e-6 relative (on-full's
            // A, B terms): allowed for beside the noise.
            const double model = 1e-6 * lambert;
            CHECK(std::abs(s.truth_1bounce - lambert) < kSigmas * s.stderr_1bounce + model);
            CHECK(std::abs(s.truth_all - lambert) < kSigmas * s.stderr_all + model);
        }
    }

    TEST_CASE("one cavity matches the masking-shadowing closed form (the ray geometry)")
    {
        // By hand, in the plane of incidence: theta_a = 30 deg, phi_a = 0, light at 20 deg, view
        // at 50 deg on the same side. Facet a (tilted towards both): n.l = cos 10, n.v = cos 20,
        // G = min(1, 2 cos 30 cos 50 / cos 20 = 1.18479, 2 cos 30 cos 20 / cos 10 = 1.65270) = 1.
        // Facet b: n.l = cos 50, n.v = cos 80, G = min(1, 6.41147, 2.53209) = 1. The weights
        // n.v / (2 cos 30 cos 50) are 0.844030 and 0.155970 (sum 1: both facets wholly seen), so
        // Lr/E0 = rho/pi (0.844030 cos 10 + 0.155970 cos 50) = rho/pi 0.931463.
        {
            const Query q{deg(20), deg(50), 0, 0, 1};
            const truth::Result r = truth::simulate_cavity(deg(30), 0, q, options(200000));
            const double by_hand = 1 / kPi * 0.931463;
            CAPTURE(r.truth_1bounce);
            CHECK(std::abs(r.truth_1bounce - by_hand) < kSigmas * r.stderr_1bounce + 2e-6);
        }
        // By hand with masking: theta_a = 45, light at 0, view at 60 deg: facet b is back-facing
        // (n.v = cos 105 < 0); facet a: n.l = cos 45, n.v = cos 15, G = min(1, 2 cos 45 cos 60 /
        // cos 15 = 0.73205, 2) = 0.73205; weight cos 15 / (2 cos 45 cos 60) = 1.36603.
        // Lr/E0 = rho/pi cos 45 (1.36603)(0.73205) = rho/pi 0.707107 (all the opening shows a).
        {
            const Query q{0, deg(60), 0, 0, 1};
            const truth::Result r = truth::simulate_cavity(deg(45), 0, q, options(200000));
            CHECK(std::abs(r.truth_1bounce - 0.707107 / kPi) < kSigmas * r.stderr_1bounce + 2e-6);
        }
        // Forward scattering through a 45 deg cavity: the lit facet is back-facing, the seen one
        // in shadow: no single bounce at all, but light does come out after two.
        {
            const Query q{deg(60), deg(60), kPi, 0, 1};
            const truth::Result r = truth::simulate_cavity(deg(45), 0, q, options(20000));
            CHECK(r.truth_1bounce == 0);
            CHECK(r.truth_all > 10 * r.stderr_all);
        }
        // The formula in vectors: shadowing alone in the plane (light at 70 deg on a 45 deg
        // cavity, G = 2 cos 45 cos 70 / cos 25 = 0.53), then out of the plane with masking and
        // shadowing on.
        struct Case {
            double theta_a, phi_a, ti, tr, phi;
        };
        const Case cases[] = {{deg(45), 0, deg(70), 0, 0},
                              {deg(50), deg(30), deg(60), deg(70), deg(20)},
                              {deg(70), deg(-40), deg(45), deg(30), deg(150)},
                              {deg(20), deg(100), deg(80), deg(85), deg(90)},
                              {deg(80), deg(10), deg(5), deg(40), deg(200)}};
        for (const Case& c : cases) {
            CAPTURE(c.theta_a);
            CAPTURE(c.phi_a);
            const Query q{c.ti, c.tr, c.phi, 0, 0.7};
            const truth::Result r = truth::simulate_cavity(c.theta_a, c.phi_a, q, options(100000));
            const double expected = cavity_closed_form(c.theta_a, c.phi_a, light_direction(c.ti),
                                                       view_direction(c.tr, c.phi), q.rho);
            CAPTURE(r.truth_1bounce);
            CAPTURE(expected);
            CHECK(std::abs(r.truth_1bounce - expected) < kSigmas * r.stderr_1bounce + 2e-6);
        }
    }

    TEST_CASE("reciprocity: f = Lr/(E0 cos theta_i) is symmetric in theta_i and theta_r")
    {
        struct Pair {
            double a, b, phi;
        };
        const Pair pairs[] = {
            {deg(20), deg(70), 0}, {deg(35), deg(60), deg(90)}, {deg(10), deg(50), deg(160)}};
        std::vector<Query> qs;
        for (double sigma : {0.3, 1.0})
            for (const Pair& p : pairs) {
                qs.push_back({p.a, p.b, p.phi, sigma, 0.8});
                qs.push_back({p.b, p.a, p.phi, sigma, 0.8});
            }
        const auto r = truth::simulate(qs, options(300000));
        for (std::size_t i = 0; i < qs.size(); i += 2) {
            CAPTURE(qs[i].theta_i);
            CAPTURE(qs[i].theta_r);
            CAPTURE(qs[i].sigma);
            const double ca = std::cos(qs[i].theta_i), cb = std::cos(qs[i + 1].theta_i);
            const auto check = [&](double va, double sa, double vb, double sb) {
                CAPTURE(va / ca);
                CAPTURE(vb / cb);
                CHECK(std::abs(va / ca - vb / cb) < kSigmas * std::hypot(sa / ca, sb / cb));
            };
            check(r[i].truth_1bounce, r[i].stderr_1bounce, r[i + 1].truth_1bounce,
                  r[i + 1].stderr_1bounce);
            check(r[i].truth_all, r[i].stderr_all, r[i + 1].truth_all, r[i + 1].stderr_all);
        }
    }

    TEST_CASE("energy: a lossless groove reflects all the light, one bounce does not")
    {
        std::vector<truth::AlbedoQuery> qs;
        for (double sigma : {0.3, 1.0, 1e6})
            for (double ti : {0.0, deg(30), deg(60), deg(80)})
                qs.push_back({ti, sigma, 1});
        for (SlopeDensity d : {SlopeDensity::solid_angle, SlopeDensity::angle}) {
            Options o = options(100000);
            o.density = d;
            const auto a = truth::albedo(qs, o);
            for (std::size_t i = 0; i < qs.size(); ++i) {
                CAPTURE(qs[i].theta_i);
                CAPTURE(qs[i].sigma);
                CAPTURE(a[i].albedo_all);
                CAPTURE(a[i].stderr_all);
                CHECK(std::abs(a[i].albedo_all - 1) < kSigmas * a[i].stderr_all);
                CHECK(a[i].albedo_1bounce < 1 - kSigmas * a[i].stderr_1bounce);
                CHECK(a[i].albedo_2bounce <= a[i].albedo_all + kSigmas * a[i].stderr_all);
            }
        }
    }

    TEST_CASE("the two albedo estimators agree (view paths against light paths), rho < 1")
    {
        std::vector<truth::AlbedoQuery> qs;
        for (double sigma : {0.4, 1.2})
            for (double ti : {deg(10), deg(50), deg(75)})
                qs.push_back({ti, sigma, 0.6});
        const Options o = options(100000);
        const auto v = truth::albedo(qs, o, AlbedoEstimator::view_sampling);
        const auto l = truth::albedo(qs, o, AlbedoEstimator::light_tracing);
        for (std::size_t i = 0; i < qs.size(); ++i) {
            CAPTURE(qs[i].theta_i);
            CAPTURE(qs[i].sigma);
            CHECK(v[i].albedo_all <= 1 + kSigmas * v[i].stderr_all);
            CHECK(std::abs(v[i].albedo_1bounce - l[i].albedo_1bounce) <
                  kSigmas * std::hypot(v[i].stderr_1bounce, l[i].stderr_1bounce));
            CHECK(std::abs(v[i].albedo_2bounce - l[i].albedo_2bounce) <
                  kSigmas * std::hypot(v[i].stderr_2bounce, l[i].stderr_2bounce));
            CHECK(std::abs(v[i].albedo_all - l[i].albedo_all) <
                  kSigmas * std::hypot(v[i].stderr_all, l[i].stderr_all));
        }
    }

    TEST_CASE("the standard error shrinks as 1/sqrt(N)")
    {
        const Query q{deg(40), deg(55), deg(30), 0.6, 0.9};
        const truth::Result n = truth::simulate(q, options(100000));
        const truth::Result n4 = truth::simulate(q, options(400000));
        CHECK(n.stderr_1bounce / n4.stderr_1bounce == doctest::Approx(2).epsilon(0.15));
        CHECK(n.stderr_all / n4.stderr_all == doctest::Approx(2).epsilon(0.15));
    }

    TEST_CASE("deterministic: the same seed gives the same bits on 1 and 2 threads")
    {
        // 3 chunks and a partial one, 3 rows: the threads interleave differently each run.
        const std::vector<Query> qs = {
            {deg(30), deg(60), 0.3, 0.5, 1}, {deg(80), deg(10), 2.0, 1.0, 0.7}, {0, 0, 0, 0.3, 1}};
        Options one = options(3 * truth::kChunkSamples + 777, 42);
        one.threads = 1;
        Options two = one;
        two.threads = 2;
        const auto a = truth::simulate(qs, one);
        const auto b = truth::simulate(qs, two);
        const auto c = truth::simulate(qs, two);
        for (std::size_t i = 0; i < qs.size(); ++i) {
            CAPTURE(i);
            CHECK(same_bits(a[i], b[i]));
            CHECK(same_bits(b[i], c[i]));
        }
        Options other = two;
        other.seed = 43;
        const auto d = truth::simulate(qs, other);
        for (std::size_t i = 0; i < qs.size(); ++i) {
            CHECK(d[i].truth_1bounce != a[i].truth_1bounce);
            CHECK(d[i].truth_all != a[i].truth_all);
        }
        // The progress reaches all the chunks, once each.
        std::size_t calls = 0, last = 0, total = 0;
        Options watched = two;
        watched.progress = [&](std::size_t done, std::size_t all) {
            ++calls;
            last = done;
            total = all;
        };
        const auto w = truth::simulate(qs, watched);
        CHECK(same_bits(w[0], a[0]));
        CHECK(total == 4 * qs.size());
        CHECK(calls == total);
        CHECK(last == total);

        const auto e = truth::albedo({{deg(30), 0.5, 0.9}}, one);
        const auto f = truth::albedo({{deg(30), 0.5, 0.9}}, two);
        CHECK(same_bits(e[0].albedo_all, f[0].albedo_all));
        CHECK(same_bits(e[0].stderr_all, f[0].stderr_all));
    }

    TEST_CASE("the bounce cap changes only the samples that reached it (kDefaultMaxBounces)")
    {
        // rho = 1, sigma = 1, as docs/truth-measurements.md measures the cap: away from the
        // normal no path reaches 2^16, so a larger cap gives the same bits.
        Options small = options(50000), large = small;
        small.max_bounces = 1u << 16;
        large.max_bounces = 1u << 20;
        const Query away{deg(70), deg(20), 0, 1.0, 1.0};
        const truth::Result a16 = truth::simulate(away, small), a20 = truth::simulate(away, large);
        CHECK(a16.capped == 0);
        CHECK(same_bits(a16, a20));

        // Near the normal view a cap of 2^8 stops some paths: a larger cap stops fewer, leaves
        // the 1-bounce value's bits alone (the cap only ends inter-reflections) and adds light.
        small.max_bounces = 1u << 8;
        const Query near{deg(3), 0, 0, 1.0, 1.0};
        const truth::Result n8 = truth::simulate(near, small), n20 = truth::simulate(near, large);
        CHECK(n8.capped > 0);
        CHECK(n20.capped < n8.capped);
        CHECK(same_bits(n8.truth_1bounce, n20.truth_1bounce));
        CHECK(same_bits(n8.stderr_1bounce, n20.stderr_1bounce));
        CHECK(n20.truth_all > n8.truth_all);
        // Below rho = 1 the remainder bound ends every path long before any cap.
        const truth::Result lossy = truth::simulate({deg(3), 0, 0, 1.0, 0.9}, large);
        CHECK(lossy.capped == 0);
    }

    TEST_CASE("at the exact normal view the all-bounce value keeps growing with the cap")
    {
        // Light and view along the normal reach the apex of every nearly closed slot: docs/
        // truth-measurements.md has 0.400 at 2^12 and 0.419 at 2^16 (200 000 samples, seed 1).
        Options o = options(200000, 1);
        o.max_bounces = 1u << 12;
        const truth::Result c12 = truth::simulate({0, 0, 0, 1.0, 1.0}, o);
        o.max_bounces = 1u << 16;
        const truth::Result c16 = truth::simulate({0, 0, 0, 1.0, 1.0}, o);
        CAPTURE(c12.truth_all);
        CAPTURE(c16.truth_all);
        CHECK(c16.capped > 0);
        CHECK(c16.truth_all - c12.truth_all > 5 * c12.stderr_all);
    }

    TEST_CASE("the paper's retro-reflection: backscatter brighter than Lambert at sigma = 0.5")
    {
        // Oren & Nayar 1994, fig. 4-5: in the plane of incidence, the rough surface brightens
        // towards the source and darkens away from it.
        const std::vector<Query> qs = {{deg(60), deg(60), 0, 0.5, 1},
                                       {deg(60), deg(60), kPi, 0.5, 1}};
        const auto r = truth::simulate(qs, options(100000));
        const double lambert = 1 / kPi * std::cos(deg(60));
        CHECK(r[0].truth_1bounce > lambert + 10 * r[0].stderr_1bounce);
        CHECK(r[1].truth_1bounce < lambert - 10 * r[1].stderr_1bounce);
    }

    TEST_CASE("grazing, the normal and huge sigma give finite values")
    {
        const std::vector<Query> qs = {
            {kPi / 2, kPi / 2, 0, 1.0, 1}, {kPi / 2, 0, 0, 0.5, 1},
            {0, kPi / 2, 1.0, 0.5, 1},     {0, 0, 0, 1e6, 1},
            {deg(45), deg(45), 0, 1e6, 1}, {kPi / 2, kPi / 2, kPi, 1e6, 0.5}};
        for (SlopeDensity d : {SlopeDensity::solid_angle, SlopeDensity::angle}) {
            Options o = options(20000);
            o.density = d;
            for (const truth::Result& r : truth::simulate(qs, o)) {
                CHECK(std::isfinite(r.truth_1bounce));
                CHECK(std::isfinite(r.truth_all));
                CHECK(std::isfinite(r.stderr_all));
                CHECK(r.truth_all >= r.truth_1bounce);
            }
            const auto a = truth::albedo({{kPi / 2, 1.0, 1}, {0, 1e6, 1}}, o);
            CHECK(std::isfinite(a[0].albedo_all));
            CHECK(std::isfinite(a[1].albedo_all));
        }
    }

    TEST_CASE("out-of-domain inputs are refused")
    {
        const Options o = options(100);
        CHECK_THROWS_AS(truth::simulate(Query{-0.1, 0, 0, 0.3, 1}, o), std::invalid_argument);
        CHECK_THROWS_AS(truth::simulate(Query{0, kPi / 2 + 1e-9, 0, 0.3, 1}, o),
                        std::invalid_argument);
        CHECK_THROWS_AS(truth::simulate(Query{0, 0, NAN, 0.3, 1}, o), std::invalid_argument);
        CHECK_THROWS_AS(truth::simulate(Query{0, 0, 0, -1, 1}, o), std::invalid_argument);
        CHECK_THROWS_AS(truth::simulate(Query{0, 0, 0, INFINITY, 1}, o), std::invalid_argument);
        CHECK_THROWS_AS(truth::simulate(Query{0, 0, 0, 0.3, 1.01}, o), std::invalid_argument);
        CHECK_THROWS_AS(truth::simulate(Query{0, 0, 0, 0.3, NAN}, o), std::invalid_argument);
        CHECK_THROWS_AS(truth::simulate(Query{0, 0, 0, 0.3, 1}, options(1)), std::invalid_argument);
        CHECK_THROWS_AS(truth::simulate_cavity(kPi / 2, 0, Query{0, 0, 0, 0, 1}, o),
                        std::invalid_argument);
        CHECK_THROWS_AS(truth::albedo({{0, 0.3, -0.5}}, o), std::invalid_argument);
    }

    TEST_CASE("the slope samplers draw the densities they claim (Kolmogorov-Smirnov)")
    {
        // Each sampler's draws against the CDF of its density, integrated here by Simpson's rule:
        // a wrong density is still a valid surface and would pass reciprocity and energy.
        for (const truth::SlopeDensity d :
             {truth::SlopeDensity::solid_angle, truth::SlopeDensity::angle})
            for (double sigma : {0.1, 0.3, 1.0, 1.2, 1.3, 3.0, 1e6}) {
                const auto density = [&](double t) {
                    const double e = std::exp(-0.5 * (t / sigma) * (t / sigma));
                    return d == truth::SlopeDensity::solid_angle ? e * std::sin(t) : e;
                };
                const int steps = 4000; // even
                std::vector<double> cdf(steps + 1, 0.0);
                const double h = (kPi / 2) / steps;
                for (int k = 2; k <= steps; k += 2) {
                    const double a = (k - 2) * h;
                    cdf[k] =
                        cdf[k - 2] + h / 3 * (density(a) + 4 * density(a + h) + density(a + 2 * h));
                    cdf[k - 1] =
                        cdf[k - 2] + h / 2 * (density(a) + density(a + h)); // trapezoid, between
                }
                const double total = cdf[steps];
                const std::size_t n = 20000;
                std::vector<double> t = truth::sample_slope_angles(d, sigma, n, 5);
                std::sort(t.begin(), t.end());
                double worst = 0;
                for (std::size_t i = 0; i < n; ++i) {
                    REQUIRE(t[i] >= 0);
                    REQUIRE(t[i] < kPi / 2);
                    const double x = t[i] / h;
                    const int k = std::min(int(x), steps - 1);
                    const double f = (cdf[k] + (x - k) * (cdf[k + 1] - cdf[k])) / total;
                    worst = std::max(
                        {worst, std::abs(f - double(i) / n), std::abs(f - double(i + 1) / n)});
                }
                CAPTURE(sigma);
                CAPTURE(int(d));
                CHECK(worst < 1.95 / std::sqrt(double(n))); // the 0.1% critical value
            }
    }

    TEST_CASE("onlab truth: the columns, Lambert at sigma = 0, the same bytes on any thread count")
    {
        const std::string input = "theta_i,theta_r,phi,sigma,rho\n"
                                  "0.5,0.7,2,0,0.9\n"
                                  "1.0471975511965976,1.0471975511965976,0,0.5,1\n"
                                  "1.2,0.1,3.14159,1,0.5\n";
        const test::RunResult one =
            test::run_onlab({"truth", "--samples", "20000", "--threads", "1"}, input);
        REQUIRE_MESSAGE(one.exit_code == 0, one.err);
        const test::RunResult two =
            test::run_onlab({"truth", "--samples", "20000", "--threads", "2"}, input);
        REQUIRE(two.exit_code == 0);
        CHECK(one.out == two.out);
        const test::RunResult seeded =
            test::run_onlab({"truth", "--samples", "20000", "--seed", "7"}, input);
        CHECK(seeded.out != one.out);
        const std::vector<std::string> lines = test::lines_of(one.out);
        REQUIRE(lines.size() == 4);
        CHECK(lines[0] == "theta_i,theta_r,phi,sigma,rho,truth_1bounce,stderr_1bounce,truth_all,"
                          "stderr_all");
        // sigma = 0 is a flat Lambertian surface: exactly eval's lambert, with no noise
        const test::RunResult lam =
            test::run_onlab({"eval", "--models", "lambert"}, "theta_i,theta_r,phi,sigma,rho\n"
                                                             "0.5,0.7,2,0,0.9\n");
        REQUIRE(lam.exit_code == 0);
        const std::string value =
            test::lines_of(lam.out)[1].substr(std::string("0.5,0.7,2,0,0.9,").size());
        CHECK(lines[1] == "0.5,0.7,2,0,0.9," + value + ",0," + value + ",0");
        // backscatter at sigma = 0.5 is brighter than Lambert (the paper's retro-reflection)
        CHECK(csv_values(lines[2])[5] > 1 / kPi * 0.5);
        const test::RunResult with2 =
            test::run_onlab({"truth", "--samples", "2000", "--two-bounce"}, input);
        CHECK(test::lines_of(with2.out)[0].find(",truth_2bounce,stderr_2bounce") !=
              std::string::npos);
    }

    TEST_CASE("the stored V-cavity table is reproduced by the simulation, within its errors")
    {
        // docs/data/truth.csv (scripts/energy) against a fresh, smaller run of a few of its rows:
        // the stored data is what the code computes, not a file that drifted from it.
        const std::vector<std::string> stored =
            test::lines_of(test::read_file(test::source_dir() / "docs/data/truth.csv"));
        REQUIRE(stored.size() > 300);
        CHECK(stored[0].rfind(
                  "theta_i,theta_r,phi,sigma,rho,truth_1bounce,stderr_1bounce,truth_all,stderr_all",
                  0) == 0);
        std::string input = "theta_i,theta_r,phi,sigma,rho\n";
        std::vector<std::vector<double>> expected;
        for (size_t k = 1; k < stored.size(); k += 97) {
            expected.push_back(csv_values(stored[k]));
            input += format_text("%.17g,%.17g,%.17g,%.17g,%.17g\n", expected.back()[0],
                                 expected.back()[1], expected.back()[2], expected.back()[3],
                                 expected.back()[4]);
        }
        const test::RunResult fresh =
            test::run_onlab({"truth", "--samples", "100000", "--seed", "99"}, input);
        REQUIRE_MESSAGE(fresh.exit_code == 0, fresh.err);
        const std::vector<std::string> lines = test::lines_of(fresh.out);
        REQUIRE(lines.size() == expected.size() + 1);
        for (size_t i = 0; i < expected.size(); ++i) {
            const std::vector<double> cols = csv_values(lines[i + 1]);
            CAPTURE(lines[i + 1]);
            for (int v : {5, 7}) { // truth_1bounce, truth_all with their standard errors
                const double se = std::hypot(cols[v + 1], expected[i][v + 1]);
                CHECK(std::abs(cols[v] - expected[i][v]) <= 5 * se + 1e-12);
            }
        }
    }
}
