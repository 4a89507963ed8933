// cli/energy.h: albedo's and truth's options checked, each bad value named by its option.
#include <doctest/doctest.h>

#include <cmath>

#include "base/numbers.h"
#include "cli_helpers.h"

using namespace onlab;
using test::parse_words;
using test::starts_with;
using test::usage_error;

namespace {

TruthArgs truth_args(const std::vector<std::string>& options)
{
    std::vector<std::string> words{"truth"};
    words.insert(words.end(), options.begin(), options.end());
    return parse_words(words).truth;
}

AlbedoArgs albedo_args(const std::vector<std::string>& options)
{
    std::vector<std::string> words{"albedo"};
    words.insert(words.end(), options.begin(), options.end());
    return parse_words(words).albedo;
}

} // namespace

TEST_SUITE("energy")
{
    TEST_CASE("truth: the defaults --help states, and each option into the simulation's")
    {
        const truth::Options d = truth_options(truth_args({}));
        CHECK(d.samples == 1000000);
        CHECK(d.seed == 1);
        CHECK(d.threads == 0); // every CPU
        CHECK(d.density == truth::SlopeDensity::solid_angle);

        const truth::Options o =
            truth_options(truth_args({"--samples", "2", "--seed", "9007199254740992", "--threads",
                                      "3", "--slope-density", "angle"}));
        CHECK(o.samples == 2);                // the fewest: a standard error needs two
        CHECK(o.seed == 9007199254740992ull); // 2^53, the largest seed
        CHECK(o.threads == 3);
        CHECK(o.density == truth::SlopeDensity::angle);
    }

    TEST_CASE("truth: a bad value is refused naming its option and the value")
    {
        const std::vector<std::pair<std::string, std::string>> cases = {
            {"--samples", "abc"},  {"--samples", "1"},
            {"--samples", "1e12"}, {"--seed", "abc"},
            {"--seed", "-1"},      {"--seed", "1.5"},
            {"--seed", "1e17"},    {"--threads", "abc"},
            {"--threads", "0"},    {"--slope-density", "uniform"}};
        for (const auto& [option, value] : cases) {
            CAPTURE(option);
            CAPTURE(value);
            const TruthArgs a = truth_args({option, value});
            CHECK(
                starts_with(usage_error([&] { truth_options(a); }), option + " '" + value + "': "));
        }
    }

    TEST_CASE("albedo: every model but the +lut ones, sigma 0 to 1, rho 1, 0 to 85 deg and 89")
    {
        const AlbedoJob d = albedo_job(albedo_args({}));
        std::vector<Model> without_lut;
        for (const Model& m : all_models())
            if (!m.lut)
                without_lut.push_back(m);
        CHECK(d.models == without_lut);
        CHECK(d.sigmas == std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1});
        CHECK(d.rho == 1);
        REQUIRE(d.angles.size() == 19); // 0, 5, ..., 85, then 89
        CHECK(d.angles[0] == 0);
        CHECK(d.angles[17] == doctest::Approx(85 * kPi / 180));
        CHECK(d.angles[18] == doctest::Approx(89 * kPi / 180));

        const AlbedoJob j = albedo_job(
            albedo_args({"--models", "eon", "--sigmas", "0.3", "--rho", "0.5", "--angles", "0,1"}));
        CHECK(j.models == std::vector<Model>{parse_model("eon")});
        CHECK(j.sigmas == std::vector<double>{0.3});
        CHECK(j.rho == 0.5);
        CHECK(j.angles == std::vector<double>{0, 1});
    }

    TEST_CASE("albedo: a bad value is refused naming its option and the value")
    {
        const std::vector<std::pair<std::string, std::string>> cases = {
            {"--sigmas", "abc"}, {"--sigmas", "inf"}, {"--rho", "abc"},     {"--rho", "-0.5"},
            {"--angles", "abc"}, {"--angles", "1.6"}, {"--angles", "0,,1"}, {"--models", "nope"}};
        for (const auto& [option, value] : cases) {
            CAPTURE(option);
            CAPTURE(value);
            const AlbedoArgs a = albedo_args({option, value});
            CHECK(starts_with(usage_error([&] { albedo_job(a); }), option + " '" + value + "': "));
        }
        CHECK(starts_with(usage_error([] {
                              albedo_job(albedo_args({"--markdown", "/nonexistent/x.md"}));
                          }),
                          "cannot write '/nonexistent/x.md'"));
    }
}
