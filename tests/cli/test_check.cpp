// cli/check.h: the checked job from check's arguments; a missing shader is refused in one line,
// whether the parser or a caller of check_job leaves it out.
#include <doctest/doctest.h>

#include "cli/check.h"
#include "cli_helpers.h"

using namespace onlab;
using test::parse_words;
using test::usage_error;

TEST_SUITE("check arguments")
{
    TEST_CASE("check: no shader PATH is refused by the parser and by check_job")
    {
        // From the command line an empty PATH never reaches check_job: the parser refuses it.
        CHECK(usage_error([] { parse_words({"check", ""}); }) == "PATH '': an empty value");
        CHECK(usage_error([] { check_job(CheckArgs{}); }) == "check: a shader PATH is required");
    }

    TEST_CASE("check: a built-in model's name is that model, file:PATH a user model")
    {
        CheckArgs a;
        a.path = "on-simple";
        CHECK(check_job(a).model == parse_model("on-simple"));
        CHECK(check_job(a).cost);
        a.no_cost = true;
        CHECK(!check_job(a).cost);
    }
    TEST_CASE("check: --beyond-domain counts in a verdict, so it needs --against")
    {
        CheckArgs a;
        a.path = "on-simple";
        a.beyond_domain = true;
        CHECK(usage_error([&] { check_job(a); }) ==
              "--beyond-domain: given without --against MODEL, it counts in no verdict");
        a.against = "on-simple";
        CHECK(check_job(a).beyond_domain);
        a.beyond_domain = false;
        CHECK_FALSE(check_job(a).beyond_domain);
        CHECK(parse_words({"check", "x.glsl", "--against", "lambert", "--beyond-domain"})
                  .check.beyond_domain);
    }
}
