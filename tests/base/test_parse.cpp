// base/parse.h: strict numbers (parse_finite), bounded whole numbers, sizes, number lists and the
// escaping of user text for one-line messages, against what parse.h promises.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "base/errors.h"
#include "base/parse.h"
#include "usage_error.h"

using onlab::test::usage_error;

using namespace onlab;

namespace {

bool refused(const std::string& text) { return !parse_finite(text).has_value(); }

} // namespace

TEST_SUITE("parse")
{
    TEST_CASE("parse_finite takes decimal and scientific notation, the whole text")
    {
        CHECK(parse_finite("1.5") == 1.5);
        CHECK(parse_finite("-2e3") == -2000);
        CHECK(parse_finite("0") == 0);
        CHECK(parse_finite("2.5E-1") == 0.25);
        CHECK(parse_finite("+1") == 1); // a leading '+' is a number's own sign
        CHECK(parse_finite("+0.5e1") == 5);
    }

    TEST_CASE("parse_finite refuses hex floats, stray signs, spaces, and what is not finite")
    {
        for (const char* text : {"0x10", "0x1p3", "0X1P-2", "+-1", "-+1", "++1", "+", "-", "", " 1",
                                 "1 ", "1,5", "1.5x", "abc"}) {
            CAPTURE(text);
            CHECK(refused(text));
        }
        for (const char* text : {"1e400", "-1e400", "inf", "-inf", "infinity", "nan", "NaN"}) {
            CAPTURE(text);
            CHECK(refused(text));
        }
    }

    TEST_CASE("parse_whole_pair: AxB, each whole and within the bounds, or one line naming both")
    {
        CHECK(parse_whole_pair("--grid", "4x6", 1, 128, "ROWSxCOLUMNS") == std::pair(4, 6));
        CHECK(parse_whole_pair("--grid", "1x128", 1, 128, "ROWSxCOLUMNS") == std::pair(1, 128));
        CHECK(usage_error([] { parse_whole_pair("--grid", "0x6", 1, 128, "ROWSxCOLUMNS"); }) ==
              "--grid '0x6': expected ROWSxCOLUMNS, whole numbers from 1 to 128");
        for (const char* text : {"4", "4x", "x6", "4x6x1", "4x1.5", "4x129", "axb", "4x6 ", ""}) {
            CAPTURE(text);
            CHECK_THROWS_AS(parse_whole_pair("--grid", text, 1, 128, "ROWSxCOLUMNS"), UsageError);
        }
    }

    TEST_CASE("parse_whole: whole numbers from min to max, the bounds included")
    {
        CHECK(parse_whole("--n", "3", 1, 5) == 3);
        CHECK(parse_whole("--n", "1", 1, 5) == 1);
        CHECK(parse_whole("--n", "5", 1, 5) == 5);
        CHECK(parse_whole("--n", "-2", -3, 0) == -2);
        CHECK(parse_whole("--n", "2e1", 0, 100) == 20); // scientific notation is a number too
        CHECK(usage_error([] { parse_whole("--n", "0", 1, 5); }) ==
              "--n '0': expected a whole number from 1 to 5");
        CHECK(usage_error([] { parse_whole("--n", "6", 1, 5); }) ==
              "--n '6': expected a whole number from 1 to 5");
        for (const char* text : {"2.5", "abc", "", "nan", "1e400", "0x3"}) {
            CAPTURE(text);
            CHECK(usage_error([&] {
                      parse_whole("--frames", text, 1, 5);
                  }).rfind(std::string("--frames '") + text + "'", 0) == 0);
        }
        CHECK_THROWS_AS(parse_positive_int("--threads", "0", 10), UsageError); // min 1
        CHECK(parse_positive_int("--threads", "10", 10) == 10);
        CHECK_THROWS_AS(parse_positive_int("--threads", "11", 10), UsageError);
    }

    TEST_CASE("parse_size: WIDTHxHEIGHT, whole numbers from 1 up")
    {
        const Size s = parse_size("--size", "1280x720");
        CHECK(s.width == 1280);
        CHECK(s.height == 720);
        const Size one = parse_size("--size", "1x1");
        CHECK(one.width == 1);
        CHECK(one.height == 1);
        CHECK(usage_error([] { parse_size("--size", "1280"); }) ==
              "--size '1280': expected WIDTHxHEIGHT, for example 1280x720");
        CHECK(usage_error([] { parse_size("--size", "2x2x2"); }) ==
              "--size '2x2x2': expected WIDTHxHEIGHT, for example 1280x720");
        for (const char* text : {"0x5", "5x0", "-5x5", "1.5x2", "5x", "x5", "ax5", "1e9x1"}) {
            CAPTURE(text);
            CHECK(usage_error([&] { parse_size("--size", text); }) ==
                  std::string("--size '") + text +
                      "': width and height must be whole numbers from 1 up");
        }
    }

    TEST_CASE("parse_sigmas: finite numbers, none negative, every item present")
    {
        CHECK(parse_sigmas("--sigmas", "0,0.5,1") == std::vector<double>{0, 0.5, 1});
        CHECK(parse_sigmas("--sigmas", "2") == std::vector<double>{2});
        CHECK(usage_error([] { parse_sigmas("--sigmas", "0,-1"); }) ==
              "--sigmas '0,-1': sigma -1 is negative (sigma is a standard deviation)");
        CHECK(usage_error([] { parse_sigmas("--sigmas", "-0.1"); }) ==
              "--sigmas '-0.1': sigma -0.1 is negative (sigma is a standard deviation)");
        CHECK(usage_error([] { parse_sigmas("--sigmas", "0,,1"); }) ==
              "--sigmas '0,,1': sigma '' is not a finite number");
        CHECK(usage_error([] { parse_sigmas("--sigmas", "0,"); }) ==
              "--sigmas '0,': sigma '' is not a finite number");
        CHECK(usage_error([] { parse_sigmas("--sigmas", "inf"); }) ==
              "--sigmas 'inf': sigma 'inf' is not a finite number");
    }

    TEST_CASE("parse_indices: whole numbers below the count, named by what they index")
    {
        CHECK(parse_indices("--difference", "0,2", 4, "row") == std::vector<int>{0, 2});
        CHECK(parse_indices("--difference", "3", 4, "row") == std::vector<int>{3});
        CHECK(usage_error([] { parse_indices("--difference", "4", 4, "row"); }) ==
              "--difference '4': row 4 is not a row number from 0 to 3");
        CHECK_THROWS_AS(parse_indices("--difference", "-1", 4, "row"), UsageError);
        CHECK_THROWS_AS(parse_indices("--difference", "1.5", 4, "row"), UsageError);
        CHECK(usage_error([] { parse_indices("--difference", "0", 0, "row"); }) ==
              "--difference '0': there is no row to choose");
    }

    TEST_CASE("parse_incidence_angles: radians from 0 up to, not including, pi/2")
    {
        CHECK(parse_incidence_angles("--angles", "0,1.5") == std::vector<double>{0, 1.5});
        CHECK_THROWS_AS(parse_incidence_angles("--angles", "1.5708"), UsageError); // > pi/2
        CHECK_THROWS_AS(parse_incidence_angles("--angles", "-0.1"), UsageError);
        CHECK(usage_error([] {
                  parse_incidence_angles("--angles", "1.6");
              }).rfind("--angles '1.6': angle 1.6 must be within [0, pi/2)", 0) == 0);
    }

    TEST_CASE("parse_light: THETA_DEG,PHI_DEG with theta from 0 to 180")
    {
        const LightAngles a = parse_light("--light", "45,135");
        CHECK(a.theta_deg == 45);
        CHECK(a.phi_deg == 135);
        const LightAngles b = parse_light("--light", "180,-30");
        CHECK(b.theta_deg == 180);
        CHECK(b.phi_deg == -30);
        for (const char* text : {"45", "45,135,0", "45,nan", "a,b", ""}) {
            CAPTURE(text);
            CHECK(usage_error([&] { parse_light("--light", text); }) ==
                  std::string("--light '") + text +
                      "': expected THETA_DEG,PHI_DEG, for example 45,135");
        }
        CHECK_THROWS_AS(parse_light("--light", "181,0"), UsageError);
        CHECK_THROWS_AS(parse_light("--light", "-1,0"), UsageError);
    }

    TEST_CASE("parse_rho: a number from 0 to 1")
    {
        CHECK(parse_rho("--rho", "0") == 0);
        CHECK(parse_rho("--rho", "1") == 1);
        CHECK(parse_rho("--rho", "0.5") == 0.5);
        for (const char* text : {"1.01", "-0.5", "nan", "abc"}) {
            CAPTURE(text);
            CHECK(usage_error([&] { parse_rho("--rho", text); }) ==
                  std::string("--rho '") + text + "': the albedo must be a number within [0, 1]");
        }
    }

    TEST_CASE("printable escapes control characters as JSON does, and nothing else")
    {
        CHECK(printable("plain text, 45,135 'quoted'") == "plain text, 45,135 'quoted'");
        CHECK(printable("a\nb") == "a\\nb");
        CHECK(printable("a\rb") == "a\\rb");
        CHECK(printable("a\tb") == "a\\tb");
        CHECK(printable("\x1b[31m") == "\\u001b[31m");
        CHECK(printable(std::string("a\0b", 3)) == "a\\u0000b");
        CHECK(printable("\x01\x1f") == "\\u0001\\u001f");
        CHECK(printable("\xc3\xa9") == "\xc3\xa9"); // UTF-8 (e acute) is not a control character
        CHECK(printable("") == "");
    }

    TEST_CASE("printable escapes C1 controls, bidi and zero-width characters, and bytes not UTF-8")
    {
        // The file names: a CR, an ESC sequence, a CI log command after a newline.
        CHECK(printable("a\r::error file=x::pwned") == "a\\r::error file=x::pwned");
        CHECK(printable("x\n::error::y") == "x\\n::error::y");
        CHECK(printable("\xc2\x85next") == "\\u0085next"); // NEL, a C1 line break
        CHECK(printable("\xc2\x9b[31m") == "\\u009b[31m"); // CSI, the C1 escape
        CHECK(printable("ab\xe2\x80\xae"
                        "cba") == "ab\\u202ecba"); // RIGHT-TO-LEFT OVERRIDE
        CHECK(printable("\xe2\x81\xa6x\xe2\x81\xa9") == "\\u2066x\\u2069"); // isolates
        CHECK(printable("\xe2\x80\x8b\xef\xbb\xbf") == "\\u200b\\ufeff");   // zero width, BOM
        CHECK(printable("a\xe2\x80\xa8"
                        "b") == "a\\u2028b"); // LINE SEPARATOR
        CHECK(printable("\x7f") == "\\u007f");
        // Not UTF-8: a stray continuation byte, a cut sequence, an overlong '/', a surrogate,
        // a value past U+10FFFF, a byte that never starts one.
        CHECK(printable("a\x80"
                        "b") == "a\\x80b");
        CHECK(printable("a\xe2\x80") == "a\\xe2\\x80");
        CHECK(printable("\xc0\xaf") == "\\xc0\\xaf");
        CHECK(printable("\xed\xa0\x80") == "\\xed\\xa0\\x80");
        CHECK(printable("\xf4\x90\x80\x80") == "\\xf4\\x90\\x80\\x80");
        CHECK(printable("\xff") == "\\xff");
        // Printable text beyond ASCII is kept: Greek, CJK, an emoji.
        CHECK(printable("\xcf\x83 \xe8\xa7\x92 \xf0\x9f\x98\x80") ==
              "\xcf\x83 \xe8\xa7\x92 \xf0\x9f\x98\x80");
        // Whatever the input, the output is printable ASCII or UTF-8 that escapes nothing.
        std::string every;
        for (int b = 0; b < 256; ++b)
            every += static_cast<char>(b);
        const std::string once = printable(every);
        CHECK(printable(once) == once);
        CHECK(once.find('\n') == std::string::npos);
        CHECK(once.find('\r') == std::string::npos);
    }

    TEST_CASE("closest_name: a hint only when the word is one slip from a name, else none")
    {
        const std::vector<std::string> options = {"--size", "--sigmas", "--scene", "--light"};
        CHECK(closest_name("--sigma", options) == "--sigmas");  // one letter short
        CHECK(closest_name("--sigmaz", options) == "--sigmas"); // one letter wrong
        CHECK(closest_name("--lihgt", options) == "--light");   // two letters swapped
        CHECK(closest_name("--SIZE", options) == "--size");     // case aside
        CHECK(closest_name("--sig", options) == "--sigmas");    // the only name it begins
        CHECK(closest_name("--s", options) == "");              // begins three: no guess
        CHECK(closest_name("--colour", options) == "");         // nothing near
        CHECK(closest_name("", options) == "");
        CHECK(closest_name("x", {}) == "");
        const std::vector<std::string> models = {"lambert", "on-full", "on-simple", "eon"};
        CHECK(closest_name("on-fill", models) == "on-full");
        CHECK(closest_name("On-Full", models) == "on-full");
        CHECK(closest_name("lambret", models) == "lambert");
        CHECK(closest_name("eom", models) == "eon"); // a short word: one edit
        CHECK(closest_name("oren", models) == "");   // two from eon is too far for 4 letters
        CHECK(closest_name("oren-nayar", models) == "");
        // The first of equally close names, in the order given.
        CHECK(closest_name("ab", {"aa", "bb"}) == "aa");
        CHECK(did_you_mean("on-fill", models) == " (did you mean 'on-full'?)");
        CHECK(did_you_mean("oren", models) == "");
    }
}
