// cli/sweep.h: --sweep parsed, each frame's scene and its file name.
#include <doctest/doctest.h>

#include "base/errors.h"
#include "brdf/roughness_units.h"
#include "cli/sweep.h"
#include "usage_error.h"

using namespace onlab;
using test::usage_error;

TEST_SUITE("sweep")
{
    TEST_CASE("a sweep steps evenly from FROM to TO, both ends included")
    {
        const Sweep s = parse_sweep("light-theta=0:85:18");
        CHECK(s.param == SweepParam::light_theta);
        CHECK(s.frames == 18);
        CHECK(sweep_value(s, 0) == 0);
        CHECK(sweep_value(s, 17) == 85);
        CHECK(sweep_value(s, 1) == doctest::Approx(5));
        CHECK(sweep_value(parse_sweep("light-phi=360:0:2"), 1) == 0); // downwards too
        CHECK(sweep_value(parse_sweep("sigma=0.3:1:1"), 0) == 0.3);   // one frame: FROM
    }

    TEST_CASE("each frame's scene has the value set and a caption naming it")
    {
        GridScene scene;
        const GridScene t = sweep_frame(scene, parse_sweep("light-theta=0:80:3"), 1);
        CHECK(t.light_theta_deg == 40);
        CHECK(t.light_phi_deg == scene.light_phi_deg);
        CHECK(t.sigmas == scene.sigmas);
        CHECK(t.caption == "frame 2/3: light theta = 40 deg;");
        const GridScene p = sweep_frame(scene, parse_sweep("light-phi=0:90:4"), 3);
        CHECK(p.light_phi_deg == 90);
        CHECK(p.caption == "frame 4/4: light azimuth = 90 deg;");
        const GridScene s = sweep_frame(scene, parse_sweep("sigma=0:1:5"), 2);
        CHECK(s.sigmas == std::vector<double>{0.5});
        CHECK(s.caption == "frame 3/5: sigma = 0.5 rad;");
        const GridScene r = sweep_frame(scene, parse_sweep("r=0:0.8:3"), 1);
        REQUIRE(r.sigmas.size() == 1);
        CHECK(fon_r_of_sigma(r.sigmas[0]) == doctest::Approx(0.4));
        CHECK(r.roughness_unit == RoughnessUnit::r);
        CHECK(r.caption == "frame 2/3: r = 0.4;");
    }

    TEST_CASE("frames go into one GIF or a numbered file each")
    {
        CHECK(sweep_is_gif("a/b.GIF"));
        CHECK(sweep_frame_path("a/b.gif", 3) == "a/b.gif");
        CHECK(sweep_frame_path("f/x-%03d.png", 7) == "f/x-007.png");
        CHECK(sweep_frame_path("x%d.exr", 12) == "x12.exr");
        CHECK_THROWS_AS(sweep_frame_path("x.png", 0), UsageError);
        CHECK_THROWS_AS(sweep_frame_path("x-%d-%d.png", 0), UsageError);
    }

    TEST_CASE("a bad sweep is refused in one line naming the bad part")
    {
        CHECK(usage_error([] { parse_sweep("light-thta=0:1:2"); }) ==
              "--sweep 'light-thta=0:1:2': 'light-thta' is not a swept parameter: light-theta, "
              "light-phi, sigma or r (did you mean 'light-theta'?)");
        CHECK(usage_error([] { parse_sweep("sigma=0:1"); }) ==
              "--sweep 'sigma=0:1': PARAM=FROM:TO:N expected, FROM and TO numbers, N a whole "
              "number");
        CHECK(usage_error([] { parse_sweep("light-theta=0:181:2"); }) ==
              "--sweep 'light-theta=0:181:2': light-theta 181 is outside [0, 180] deg");
        CHECK(usage_error([] { parse_sweep("sigma=0:1:2.5"); }) ==
              "--sweep 'sigma=0:1:2.5': N 2.5 is not a whole number of frames from 1 to 1000");
        // r's top is max_mapped_r(), 0.9 less a little: said as --roughness says it, not as an
        // interval whose printed end is the value refused.
        CHECK(usage_error([] { parse_sweep("r=0:0.9:2"); }) ==
              "--sweep 'r=0:0.9:2': r 0.9 is not below 0.9: r(sigma) of docs/roughness.md tends "
              "to 0.9 as sigma grows, and no sigma reaches it");
        CHECK_THROWS_AS(parse_sweep("r=-0.1:0.5:2"), UsageError);
        CHECK_THROWS_AS(parse_sweep("sigma=-1:1:2"), UsageError);
        CHECK_THROWS_AS(parse_sweep("sigma=0:1:1001"), UsageError);
    }
}
