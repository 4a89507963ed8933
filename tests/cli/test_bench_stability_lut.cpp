// cli/bench_stability_lut.h: bench's options and lut's job checked, each bad value named by its
// option.
#include <doctest/doctest.h>

#include "cli_helpers.h"

using namespace onlab;
using test::parse_words;
using test::starts_with;
using test::usage_error;

namespace {

BenchArgs bench_args(const std::vector<std::string>& options)
{
    std::vector<std::string> words{"bench"};
    words.insert(words.end(), options.begin(), options.end());
    return parse_words(words).bench;
}

} // namespace

TEST_SUITE("bench_stability_lut")
{
    TEST_CASE("bench: the defaults --help states")
    {
        const BenchOptions o = bench_options(bench_args({}));
        CHECK(o.width == 1280);
        CHECK(o.height == 720);
        CHECK(o.frames == 30);
        CHECK(o.samples == 4);
        CHECK(o.models == all_models());
        // both: per model, and again through the chapter's one program
        CHECK(o.dispatch == Dispatch::per_model);
        CHECK(o.also_uniform_switch);
        CHECK_FALSE(o.timing_only); // the accuracy passes run unless --timing-only
        CHECK(o.rows == 4);
        CHECK(o.columns == 6);
        CHECK(o.geometry == Geometry::impostor);
        CHECK_FALSE(o.also_mesh);
        CHECK(o.color_format == GL_RGBA16F);
    }

    TEST_CASE("bench: each option reaches its field")
    {
        const BenchOptions o = bench_options(
            bench_args({"--size", "64x32", "--frames", "2", "--samples", "1", "--models", "eon"}));
        CHECK(o.width == 64);
        CHECK(o.height == 32);
        CHECK(o.frames == 2);
        CHECK(o.samples == 1);
        CHECK(o.models == std::vector<Model>{parse_model("eon")});
        CHECK(bench_options(bench_args({"--timing-only"})).timing_only);
        const BenchOptions grid = bench_options(bench_args({"--grid", "64x96"}));
        CHECK(grid.rows == 64);
        CHECK(grid.columns == 96);

        const BenchOptions uniform = bench_options(bench_args({"--dispatch", "uniform"}));
        CHECK(uniform.dispatch == Dispatch::uniform_switch);
        CHECK_FALSE(uniform.also_uniform_switch);
        const BenchOptions per_model = bench_options(bench_args({"--dispatch", "per-model"}));
        CHECK(per_model.dispatch == Dispatch::per_model);
        CHECK_FALSE(per_model.also_uniform_switch);

        const BenchOptions mesh = bench_options(bench_args({"--geometry", "mesh"}));
        CHECK(mesh.geometry == Geometry::mesh);
        CHECK_FALSE(mesh.also_mesh);
        const BenchOptions both = bench_options(bench_args({"--geometry", "both"}));
        CHECK(both.geometry == Geometry::impostor);
        CHECK(both.also_mesh);
        CHECK(bench_options(bench_args({"--geometry", "impostor"})).geometry == Geometry::impostor);
        CHECK(bench_options(bench_args({"--format", "rgba32f"})).color_format == GL_RGBA32F);
        CHECK(bench_options(bench_args({"--format", "rgba16f"})).color_format == GL_RGBA16F);
    }

    TEST_CASE("bench: a bad value is refused naming its option and the value")
    {
        const std::vector<std::pair<std::string, std::string>> cases = {
            {"--size", "abc"},     {"--size", "0x0"},   {"--frames", "abc"},
            {"--frames", "0"},     {"--frames", "1.5"}, {"--samples", "abc"},
            {"--samples", "1000"}, {"--dispatch", "x"}, {"--models", "nope"},
            {"--grid", "4"},       {"--grid", "0x6"},   {"--grid", "4x129"},
            {"--grid", "4x6x2"},   {"--grid", "4x1.5"}, {"--geometry", "quad"},
            {"--format", "rgb8"}};
        for (const auto& [option, value] : cases) {
            CAPTURE(option);
            CAPTURE(value);
            const BenchArgs a = bench_args({option, value});
            CHECK(
                starts_with(usage_error([&] { bench_options(a); }), option + " '" + value + "': "));
        }
    }

    TEST_CASE("lut: defaults, options, and an .exr --out checked before the table is made")
    {
        const LutJob d = lut_job(parse_words({"lut"}).lut);
        CHECK(d.size == 512);
        CHECK(d.out == "lut.exr");
        CHECK_FALSE(d.chapter);
        const LutJob j =
            lut_job(parse_words({"lut", "--size", "64", "--out", "T.EXR", "--chapter"}).lut);
        CHECK(j.size == 64);
        CHECK(j.out == "T.EXR");
        CHECK(j.chapter);

        for (const char* size : {"abc", "1", "9000", "-1"}) {
            CAPTURE(size);
            const LutArgs a = parse_words({"lut", "--size", size}).lut;
            CHECK(starts_with(usage_error([&] { lut_job(a); }),
                              std::string("--size '") + size + "': "));
        }
        const LutArgs png = parse_words({"lut", "--out", "x.png"}).lut;
        CHECK(usage_error([&] { lut_job(png); }) ==
              "--out 'x.png': a lookup table is written as .exr");
    }
}
