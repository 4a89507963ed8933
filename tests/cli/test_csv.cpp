// cli/csv.h: the domain of eval's CSV (and truth's narrower one), held at its bounds, and each
// refusal naming the line, the column and the value, with a hint for an angle in degrees.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "base/numbers.h"
#include "cli/csv.h"
#include "cli_helpers.h"

using namespace onlab;
using test::usage_error;

namespace {

const std::string kHeader = "theta_i,theta_r,phi,sigma,rho\n";

std::vector<EvalRow> read(const std::string& rows, const ThetaDomain& theta = kEvalTheta)
{
    std::istringstream in(kHeader + rows);
    return read_eval_csv(in, "stdin", theta);
}

std::string refusal(const std::string& rows, const ThetaDomain& theta = kEvalTheta)
{
    return usage_error([&] { read(rows, theta); });
}

} // namespace

TEST_SUITE("csv")
{
    TEST_CASE("eval's domain is taken up to its bounds, both included")
    {
        const std::vector<EvalRow> rows =
            read("0,0,0,0,0\n3.14159265358979,3.14159265358979,6.28318530717958,1e6,1\n"
                 "0,0,-6.28318530717958,0.5,0.5\n1.5707963267948966,3.1,-3.14,1e-300,1\n");
        REQUIRE(rows.size() == 4);
        CHECK(rows[1].theta_i == doctest::Approx(kPi));
        CHECK(rows[1].sigma == 1e6);
        CHECK(rows[2].phi == doctest::Approx(-2 * kPi));
        CHECK(rows[3].line == 5);
    }

    TEST_CASE("the issue's row in degrees is refused, naming the line and the column, with a hint")
    {
        CHECK(refusal("30,60,0,0.5,1\n") == "stdin line 2: theta_i 30 is outside [0, pi] radians; "
                                            "in degrees? 30 deg is 0.523598776 rad");
        CHECK(refusal("0.5,0.5,0,0.5,1\n0.5,60,0,0.5,1\n") ==
              "stdin line 3: theta_r 60 is outside [0, pi] radians; in degrees? 60 deg is "
              "1.04719755 rad");
        CHECK(refusal("0.5,1,90,0.5,1\n") == "stdin line 2: phi 90 is outside [-2 pi, 2 pi] "
                                             "radians; in degrees? 90 deg is 1.57079633 rad");
        CHECK(refusal("0.5,1,-180,0.5,1\n") == "stdin line 2: phi -180 is outside [-2 pi, 2 pi] "
                                               "radians; in degrees? -180 deg is -3.14159265 rad");
    }

    TEST_CASE("a value outside its column's domain is refused: no hint where degrees are unlikely")
    {
        const std::vector<std::pair<std::string, std::string>> cases = {
            {"-0.1,0,0,0.5,1", "stdin line 2: theta_i -0.1 is outside [0, pi] radians"},
            {"3.2,0,0,0.5,1", "stdin line 2: theta_i 3.2 is outside [0, pi] radians; in degrees?"},
            {"0,361,0,0.5,1", "stdin line 2: theta_r 361 is outside [0, pi] radians"},
            {"0,0,6.3,0.5,1", "stdin line 2: phi 6.3 is outside [-2 pi, 2 pi] radians; in "
                              "degrees? 6.3 deg is 0.109955743 rad"},
            {"0,0,1000,0.5,1", "stdin line 2: phi 1000 is outside [-2 pi, 2 pi] radians"},
            {"0,0,0,-0.1,1", "stdin line 2: sigma -0.1 is negative"},
            {"0,0,0,2e6,1", "stdin line 2: sigma 2e6 is above 1e6 (onlab's largest sigma"},
            {"0,0,0,1e20,1", "stdin line 2: sigma 1e20 is above 1e6"},
            {"0,0,0,0.5,1.5", "stdin line 2: rho 1.5 is outside [0, 1]"},
            {"0,0,0,0.5,-0", ""}, // -0 is 0: taken
        };
        for (const auto& [row, expected] : cases) {
            CAPTURE(row);
            if (expected.empty()) {
                CHECK(read(row + "\n").size() == 1);
                continue;
            }
            const std::string message = refusal(row + "\n");
            CHECK(message.rfind(expected, 0) == 0);
            // Past the domain but within a turn (3.2, 6.3) may be degrees: the hint. More than
            // a turn (361, 1000), or below 0: none.
            if (row == "0,361,0,0.5,1" || row == "0,0,1000,0.5,1" || row.rfind("-0.1", 0) == 0)
                CHECK(message.find("degrees") == std::string::npos);
        }
    }

    TEST_CASE("truth's domain: theta within [0, pi/2], light and viewer above the surface")
    {
        CHECK(read("1.5707963267948966,1.5707963267948966,0,0.5,1\n", kTruthTheta).size() == 1);
        // 2 is a polar angle in radians, below the surface: no talk of degrees.
        CHECK(refusal("0,2,0,0.5,1\n", kTruthTheta) ==
              "stdin line 2: theta_r 2 is outside [0, pi/2] radians (light and viewer above the "
              "surface)");
        CHECK(refusal("30,0,0,0.5,1\n", kTruthTheta) ==
              "stdin line 2: theta_i 30 is outside [0, pi/2] radians (light and viewer above the "
              "surface); in degrees? 30 deg is 0.523598776 rad");
        // eval takes the row that truth refuses.
        CHECK(read("0,2,0,0.5,1\n").size() == 1);
    }

    TEST_CASE("a long number in a refusal is cut, so that the line stays short")
    {
        const std::string digits = "4." + std::string(200, '0');
        const std::string message = refusal(digits + ",0,0,0.5,1\n");
        CHECK(message.rfind("stdin line 2: theta_i 4.000", 0) == 0);
        CHECK(message.find(std::string(50, '0')) == std::string::npos);
        CHECK(message.size() < 200);
    }
}
