// cli/shared_options.h: --platform and --models as every subcommand reads them.
#include <doctest/doctest.h>

#include "cli/shared_options.h"
#include "cli_helpers.h"
#include "support.h"

using namespace onlab;
using test::starts_with;
using test::usage_error;

TEST_SUITE("shared_options")
{
    TEST_CASE("--platform: osmesa or egl, named as the option when bad")
    {
        CHECK(headless_platform("osmesa") == platform::HeadlessPlatform::osmesa);
        CHECK(headless_platform("egl") == platform::HeadlessPlatform::egl);
        CHECK(usage_error([] { headless_platform("vulkan"); }) ==
              "--platform 'vulkan': expected osmesa or egl");
    }

    TEST_CASE("--models: every model unless given, a bad list named as the option")
    {
        CHECK(models_or_all("") == all_models());
        CHECK(models_or_all("on-simple+lut,lambert") ==
              std::vector<Model>{parse_model("on-simple+lut"), parse_model("lambert")});
        CHECK(starts_with(usage_error([] { models_or_all("eon,nope"); }),
                          "--models 'eon,nope': unknown model 'nope'"));
    }

    TEST_CASE("--glsl-dir: as given, else the source tree's (for a binary in a build tree)")
    {
        CHECK(glsl_dir_or_default("some/dir") == std::filesystem::path("some/dir"));
        CHECK(glsl_dir_or_default("") == test::source_dir() / "glsl");
    }
}
