// onlab check's analysis on C++ stand-ins for flawed shaders: each flaw's expected figure comes
// from the flaw itself (a missing 1/pi scales by pi, sigma^2 for sigma maps sigma' = sigma^2),
// not from a run. The GLSL gallery (tests/data/user/flawed) is checked end to end in tests/e2e.
#include <doctest/doctest.h>

#include <cmath>
#include <set>

#include "base/numbers.h"
#include "brdf/albedo.h"
#include "brdf/angle_grid.h"
#include "brdf/extreme_regions.h"
#include "brdf/models.h"
#include "check_stand_ins.h"
#include "studies/check.h"
#include "usage_error.h"

using namespace onlab;
using namespace onlab::test;

TEST_SUITE("check")
{
    TEST_CASE("check: a shader without 1/pi is named after its model, with scale 1/pi")
    {
        const CheckReport r = measure_check(stand_in(ModelId::on_simple, kPi, same), "x");
        CHECK(r.closest_model().model == Model{ModelId::on_simple});
        CHECK(r.closest_model().scale == doctest::Approx(1 / kPi).epsilon(1e-3));
        CHECK(r.law_p == doctest::Approx(1).epsilon(0.01));
        CHECK(r.law_c == doctest::Approx(1).epsilon(0.01));
        // pi - 1 times Lambert's value facing the light, at sigma = 0 and normal incidence.
        CHECK(r.sigma0_vs_lambert_max == doctest::Approx(kPi - 1).epsilon(1e-6));
        CHECK_FALSE(check_passes(r, {ModelId::on_simple}, 1e-3));
        CHECK(r.faults.total() == 0);
    }

    TEST_CASE("check: sigma^2 passed for sigma maps as sigma' = sigma^2")
    {
        const CheckReport r = measure_check(stand_in(ModelId::on_full, 1, squared), "x");
        const ModelError& c = r.closest_model();
        CHECK(c.model == Model{ModelId::on_full});
        CHECK(c.scale == doctest::Approx(1).epsilon(1e-3));
        CHECK(r.law_p == doctest::Approx(2).epsilon(0.01));
        CHECK(r.law_c == doctest::Approx(1).epsilon(0.01));
        for (size_t s = 0; s < r.sigmas.size(); ++s)
            if (r.sigmas[s] >= 0.1)
                CHECK(c.best_sigmas[s] == doctest::Approx(squared(r.sigmas[s])).epsilon(1e-3));
        CHECK(c.corrected_max < 1e-6);
        CHECK(r.sigma0_vs_lambert_max < 1e-12); // sigma^2 = 0 at sigma = 0: still Lambert
    }

    TEST_CASE("check: onlab's own models pass against themselves")
    {
        for (ModelId id : {ModelId::on_full, ModelId::on_simple, ModelId::eon}) {
            const CheckReport r = measure_check(stand_in(id, 1, same), "x");
            CHECK(r.closest_model().model == Model{id});
            CHECK(row(r, id).max < 1e-12);
            CHECK(r.closest_model().scale == doctest::Approx(1).epsilon(1e-12));
            // The few-ULP region hands the shader vectors a few 2^-24 longer than the unit
            // directions the reference gets: even in double the values move by ~1e-6 there.
            CHECK(row(r, id).region_max < 2e-6);
            CHECK(check_passes(r, {id}, 2e-6));
        }
    }

    TEST_CASE("check: Lambert is closest to itself, though every model at sigma' = 0 fits it")
    {
        const CheckReport r = measure_check(stand_in(ModelId::lambert, 1, same), "x");
        CHECK(r.closest_model().model == Model{ModelId::lambert});
        CHECK(r.sigma0_vs_lambert_max < 1e-12);
        CHECK(r.reciprocity_max < 1e-12);
        // An Oren-Nayar model fits Lambert exactly at sigma' = 0.
        CHECK(row(r, ModelId::on_full).corrected_max < 1e-12);
    }

    TEST_CASE("check: NaN where N.L exceeds 1 shows in that region and fails the verdict")
    {
        const ShaderBatch base = stand_in(ModelId::on_simple, 1, same);
        const ShaderBatch nan_above_1 = [&](const std::vector<EvalPoint>& points) {
            std::vector<double> v = base(points);
            for (size_t k = 0; k < points.size(); ++k)
                if (points[k].l.z > 1 || points[k].v.z > 1) // acos(x > 1)
                    v[k] = NAN;
            return v;
        };
        const CheckReport r = measure_check(nan_above_1, "x");
        CHECK(r.closest_model().model == Model{ModelId::on_simple});
        CHECK(region(r, "N.L, N.V a few ULP above 1").faults.nan > 0);
        CHECK(region(r, "sigma extremes").faults.nan == 0);
        CHECK_FALSE(check_passes(r, {ModelId::on_simple}, 1e9));
    }

    TEST_CASE("check: cos(phi) without max(0, .) goes negative in back-scatter")
    {
        const auto flawed = [](const std::vector<EvalPoint>& points) {
            std::vector<double> v;
            for (const EvalPoint& p : points)
                v.push_back(simple_on(p, false));
            return v;
        };
        const CheckReport r = measure_check(flawed, "x");
        // The model written, or the full model's L1, whose C2 cos(phi) tan(beta) term keeps both
        // signs of cos(phi) as the flawed eq. 47 now does.
        const Model closest = r.closest_model().model;
        CHECK((closest == Model{ModelId::on_simple} || closest == Model{ModelId::on_full_l1}));
        // sigma = pi/2, theta_i = theta_r = 60, phi = pi: A = 0.559, B sin(a) tan(b) = 0.65.
        CHECK(r.faults.negative > 0);
        CHECK(region(r, "L1 negative (sigma > 0.66, grazing back-scatter)").faults.negative > 0);
        // cos(phi) >= 0 is the paper's model: the error lies at phi > 90 deg alone.
        CHECK(row(r, ModelId::on_simple).sigma_max.front() < 1e-12); // sigma = 0: no B term
        CHECK_FALSE(check_passes(r, {ModelId::on_simple}, 1e9));
    }

    TEST_CASE("check: the written-out eq. 47 is on-simple")
    {
        const auto written = [](const std::vector<EvalPoint>& points) {
            std::vector<double> v;
            for (const EvalPoint& p : points)
                v.push_back(simple_on(p, true));
            return v;
        };
        const CheckReport r = measure_check(written, "x");
        CHECK(r.closest_model().model == Model{ModelId::on_simple});
        CHECK(row(r, ModelId::on_simple).max < 1e-9);
    }

    TEST_CASE("check: the furnace albedo from one batch is the per-point quadrature's")
    {
        const std::vector<AlbedoCheck> a =
            furnace_albedo(stand_in(ModelId::on_full, 1, same), {0.0, 0.3, 1.0});
        REQUIRE(a.size() == 3);
        CHECK(a[0].max == doctest::Approx(1).epsilon(1e-9)); // Lambert's, at every theta_i
        for (const AlbedoCheck& c : a) {
            const Albedo direct = directional_albedo(Model{ModelId::on_full},
                                                     c.theta_i_deg * kPi / 180, c.sigma, 1.0);
            CHECK(c.max == doctest::Approx(direct.value).epsilon(1e-12));
            for (double t : {0.0, 30.0, 60.0, 85.0}) // the largest is the largest
                CHECK(directional_albedo(Model{ModelId::on_full}, t * kPi / 180, c.sigma, 1.0)
                          .value <= c.max + 1e-12);
        }
    }

    TEST_CASE("check: the verdict names a model check does not measure")
    {
        const CheckReport r = measure_check(stand_in(ModelId::lambert, 1, same), "x");
        const std::string message = test::usage_error([&] {
            check_passes(r, Model{ModelId::on_simple, true}, 1);
        });
        CHECK(message.find("on-simple+lut") != std::string::npos);
    }
    TEST_CASE("check: a shader off only in a region off grazing fails the verdict there")
    {
        // on-simple's values, half as high again at sigma >= 10: the grid (sigma <= pi/2) sees
        // nothing, the "sigma extremes" region does, at theta of 0 too (off grazing).
        const ShaderBatch base = stand_in(ModelId::on_simple, 1, same);
        const ShaderBatch off = [&](const std::vector<EvalPoint>& points) {
            std::vector<double> v = base(points);
            for (size_t k = 0; k < points.size(); ++k)
                if (points[k].sigma >= 10)
                    v[k] *= 1.5;
            return v;
        };
        const CheckReport r = measure_check(off, "x");
        CHECK(row(r, ModelId::on_simple).max < 1e-12);
        // Facing the light at sigma -> inf, A = 1/2: the value is 1/2 in pi Lr/(rho E0), so the
        // region is at least 1/4 off.
        CHECK(row(r, ModelId::on_simple).region_max >= 0.25 - 1e-9);
        CHECK_FALSE(check_passes(r, {ModelId::on_simple}, 1e-3));
        // Against another model than the closest, the regions count as well.
        CHECK(row(r, ModelId::on_full).region_max > 0);
        const CheckReport exact = measure_check(base, "x");
        CHECK(row(exact, ModelId::on_simple).region_max < 2e-6); // the few-ULP region, above
        CHECK(check_passes(exact, {ModelId::on_simple}, 2e-6));
    }

    TEST_CASE("check: NaN only at the furnace's grazing nodes is counted and fails the verdict")
    {
        // The view cosines the furnace evaluates off grazing (theta_r > 80 deg) that neither the
        // grid nor any region probe has: the stand-in breaks there alone.
        std::set<double> furnace, seen;
        const ShaderBatch record = [&](const std::vector<EvalPoint>& points) {
            for (const EvalPoint& p : points)
                if (p.v.z > 0 && p.v.z < std::cos(80 * kPi / 180))
                    furnace.insert(p.v.z);
            return std::vector<double>(points.size(), 0.0);
        };
        furnace_albedo(record, {0.0});
        for (const EvalPoint& p : eval_points(dense_angle_grid()))
            seen.insert(p.v.z);
        for (const Region& region : extreme_regions())
            for (const Probe& p : region.probes)
                seen.insert(p.v.z);
        std::set<double> only;
        for (double z : furnace)
            if (!seen.count(z))
                only.insert(z);
        REQUIRE_FALSE(only.empty());
        const ShaderBatch base = stand_in(ModelId::on_full, 1, same);
        const ShaderBatch broken = [&](const std::vector<EvalPoint>& points) {
            std::vector<double> v = base(points);
            for (size_t k = 0; k < points.size(); ++k)
                if (only.count(points[k].v.z))
                    v[k] = NAN;
            return v;
        };
        const CheckReport r = measure_check(broken, "x");
        size_t in_regions = 0, in_furnace = 0;
        for (const RegionCheck& g : r.regions)
            in_regions += g.faults.nan + g.beyond_faults.nan;
        for (const AlbedoCheck& a : r.albedo)
            in_furnace += a.faults.nan;
        CHECK(in_regions == 0);
        CHECK(in_furnace > 0);
        CHECK(r.faults.nan == in_furnace); // the grid has none either
        CHECK(row(r, ModelId::on_full).max < 1e-12);
        CHECK_FALSE(check_passes(r, {ModelId::on_full}, 1));
    }

    TEST_CASE("check: reciprocity of f_r proportional to cos(theta_r)")
    {
        // u = rho/pi l.z v.z^2: f_r(l, v) = rho/pi cos^2(theta_r), f_r(v, l) = rho/pi
        // cos^2(theta_i). pi |difference| / rho = |cos^2 theta_r - cos^2 theta_i|, largest off
        // grazing at theta 0 against 80 deg (both on the grid): 1 - cos^2(80) = sin^2(80).
        const ShaderBatch shader = [](const std::vector<EvalPoint>& points) {
            std::vector<double> v;
            for (const EvalPoint& p : points)
                v.push_back(p.l.z > 0 && p.v.z > 0 ? p.rho / kPi * p.l.z * p.v.z * p.v.z : 0.0);
            return v;
        };
        const CheckReport r = measure_check(shader, "x");
        const double s80 = std::sin(80 * kPi / 180);
        CHECK(r.reciprocity_max == doctest::Approx(s80 * s80).epsilon(1e-9));
        // onlab's models are reciprocal (exactly, in double).
        CHECK(measure_check(stand_in(ModelId::on_full, 1, same), "x").reciprocity_max < 1e-12);
    }

    TEST_CASE("check: the albedo exceeds 1 at every theta_i with no 1/pi, and nowhere for Lambert")
    {
        // pi times an albedo of ~1 (on-simple's, at least ~0.8 at every sigma of the sweep).
        const std::vector<AlbedoCheck> over =
            furnace_albedo(stand_in(ModelId::on_simple, kPi, same), {0.0, 0.3, kPi / 2});
        for (const AlbedoCheck& a : over) {
            CHECK(a.exceeds);
            CHECK(a.exceeds_at_deg ==
                  std::vector<double>{0, 15, 30, 45, 60, 70, 80, 85, 89}); // every theta_i
        }
        // Lambert's albedo is 1 at every theta_i, within the quadrature's bound.
        for (const AlbedoCheck& a :
             furnace_albedo(stand_in(ModelId::lambert, 1, same), {0.0, 1.0})) {
            CHECK_FALSE(a.exceeds);
            CHECK(a.exceeds_at_deg.empty());
            CHECK(a.faults.total() == 0);
        }
    }
}
