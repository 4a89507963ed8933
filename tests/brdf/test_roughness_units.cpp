// r in [0, 1] against sigma: the mapping of docs/roughness.md, and its inverse.
#include <doctest/doctest.h>

#include <cmath>

#include "base/errors.h"
#include "brdf/roughness_units.h"
#include "usage_error.h"

using namespace onlab;

TEST_SUITE("brdf")
{
    TEST_CASE("r(sigma) is docs/roughness.md's table, and sigma_of_fon_r inverts it")
    {
        // The table's rows, computed there from B/A of eq. 47 by hand: sigma -> r.
        const double table[][2] = {{0, 0},        {0.1, 0.0457}, {0.2, 0.1464},
                                   {0.3, 0.2520}, {0.5, 0.4218}, {0.8, 0.5887},
                                   {1, 0.6615},   {2, 0.8179},   {10, 0.8962}};
        for (const auto& [sigma, r] : table) {
            CAPTURE(sigma);
            CHECK(fon_r_of_sigma(sigma) == doctest::Approx(r).epsilon(6e-4));
            // B/A in closed form, apart from the model code: 0.45 s2/(s2 + 0.09) over
            // 1 - 0.5 s2/(s2 + 0.33).
            const double s2 = sigma * sigma;
            const double ba = 0.45 * s2 / (s2 + 0.09) / (1 - 0.5 * s2 / (s2 + 0.33));
            CHECK(fon_r_of_sigma(sigma) == doctest::Approx(ba).epsilon(1e-14));
        }
        for (double r : {0.0, 1e-6, 0.1, 0.25, 0.4218, 0.5, 0.75, 0.85, 0.89}) {
            CAPTURE(r);
            const double sigma = sigma_of_fon_r(r);
            CHECK(std::abs(fon_r_of_sigma(sigma) - r) <= 1e-13);
        }
        CHECK(sigma_of_fon_r(0) == 0);
        CHECK(max_mapped_r() < 0.9);
        CHECK(max_mapped_r() > 0.8999);
        CHECK(in_unit(0.5, RoughnessUnit::sigma_rad) == 0.5);
        CHECK(in_unit(0.5, RoughnessUnit::r) == fon_r_of_sigma(0.5));
    }

    TEST_CASE("--roughness takes r from 0 to below 0.9 and refuses the rest, naming the value")
    {
        const std::vector<double> s = parse_roughness("--roughness", "0,0.4218,0.6615");
        REQUIRE(s.size() == 3);
        CHECK(s[1] == doctest::Approx(0.5).epsilon(1e-3));
        CHECK(s[2] == doctest::Approx(1.0).epsilon(1e-3));
        for (const char* bad : {"0.9", "1", "-0.1", "x", "0.5,", "nan"}) {
            CAPTURE(bad);
            CHECK_THROWS_AS(parse_roughness("--roughness", bad), UsageError);
        }
        const std::string m = test::usage_error([] { parse_roughness("--roughness", "0.95"); });
        CHECK(m.rfind("--roughness", 0) == 0);
        CHECK(m.find("0.95") != std::string::npos);
    }
}
