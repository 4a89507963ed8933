// onlab bench as a user runs it: every figure present and sane. Timings are printed, never
// asserted (the machines are noisy); errors are asserted where a bound is stated.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "studies/bench.h"
#include "support.h"

using namespace onlab;
using json = nlohmann::json;

TEST_SUITE("bench")
{
    TEST_CASE("bench --json has every field, lambert's ratio is 1, on-full keeps its bound")
    {
        const test::TempDir dir("bench");
        const test::RunResult r =
            test::run_onlab({"bench", "--size", "320x180", "--frames", "3", "--models",
                             "lambert,on-full,on-simple+lut,chapter-full", "--json",
                             (dir / "b.json").string(), "--markdown", (dir / "b.md").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        CHECK(r.err.find("bench: timing") != std::string::npos); // progress on stderr
        const json j = json::parse(test::read_file(dir / "b.json"));
        for (const char* key : {"renderer", "cpus", "lp_num_threads", "size", "frames", "models"})
            CHECK_MESSAGE(j.contains(key), key);
        CHECK(j["frames"] == 3);
        // unlit, lambert and the three asked for, through per-model programs and then through
        // the chapter's uniform switch (the default --dispatch both)
        REQUIRE(j["models"].size() == 10);
        CHECK(j["models"][0]["dispatch"] == "per-model program");
        CHECK(j["models"][9]["dispatch"] == "uniform switch");
        CHECK(j["models"][9]["name"] == "chapter-full");
        for (const json& m : j["models"]) {
            CAPTURE(m["name"]);
            for (const char* key :
                 {"name", "ms_median", "ms_min", "ms_max", "ratio_to_lambert", "err_vs_on_full_max",
                  "err_vs_on_full_rms", "err_vs_own_max", "err_vs_own_rms", "instructions"})
                CHECK_MESSAGE(m.contains(key), key);
            CHECK(m["ms"].size() == 3);
            CHECK(m["ms_min"].get<double>() <= m["ms_median"].get<double>());
            CHECK(m["ms_median"].get<double>() <= m["ms_max"].get<double>());
            if (m["name"] == "lambert" && m["dispatch"] == "per-model program")
                CHECK(m["ratio_to_lambert"].get<double>() == doctest::Approx(1.0));
            if (m["name"] == "on-full") {
                CHECK(m["err_vs_own_max"].get<double>() <= 1e-5);
                CHECK(m["err_vs_on_full_max"].get<double>() <= 1e-5);
                if (m["dispatch"] == "per-model program") {
                    CHECK(m["frame_vs_own"]["max"].get<double>() <= 1e-5);
                    // ... over the spheres' pixels: 24 discs of radius 0.44 of a 320x180 frame's
                    // cells cover about 51% of it (an empty inputs target would measure none).
                    CHECK(m["frame_vs_own"]["count"].get<double>() > 0.4 * 320 * 180);
                }
            }
            if (!m["instructions"].is_null())
                CHECK(m["instructions"].get<int>() > 10);
        }
        CHECK(test::read_file(dir / "b.md").find("| on-full |") != std::string::npos);
    }

    TEST_CASE("the SPIR-V count grows with the model's terms")
    {
        const ShaderLibrary library(test::glsl_dir());
        const auto unlit = spirv_instruction_count(library, parse_model("unlit"));
        if (!unlit) {
            MESSAGE("glslangValidator or spirv-opt missing: no count");
            return;
        }
        const int full = *spirv_instruction_count(library, parse_model("on-full"));
        const int l1 = *spirv_instruction_count(library, parse_model("on-full-l1"));
        const int lambert = *spirv_instruction_count(library, parse_model("lambert"));
        CHECK(*unlit < lambert);
        CHECK(lambert < l1);
        CHECK(l1 < full); // L2 is more code, and specialisation drops it from on-full-l1
    }

    TEST_CASE("bench --scaling and --lut-study write their tables")
    {
        const test::TempDir dir("bench_studies");
        test::RunResult r = test::run_onlab(
            {"bench", "--scaling", "--frames", "1", "--json", (dir / "s.json").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const json s = json::parse(test::read_file(dir / "s.json"));
        CHECK(s["resolution"].size() == 7);
        CHECK(s["sphere_count"].size() == 5);
        CHECK(s["sphere_count"].back()["spheres"] == 6144);

        r = test::run_onlab(
            {"bench", "--lut-study", "--frames", "1", "--json", (dir / "l.json").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const json l = json::parse(test::read_file(dir / "l.json"));
        REQUIRE(l["tables"].size() == 80);
        double onlab_512 = -1, chapter_512 = -1;
        for (const json& t : l["tables"]) {
            if (t["size"] == 512 && t["format"] == "R32F" && t["filter"] == "linear") {
                const std::string mapping = t["mapping"];
                if (mapping.find("(onlab)") != std::string::npos)
                    onlab_512 = t["err_away_max"];
                if (mapping.find("(chapter)") != std::string::npos)
                    chapter_512 = t["err_away_max"];
            }
        }
        CHECK(onlab_512 > 0);
        CHECK(onlab_512 <= 2.5e-3); // the bound the stability tests hold the default table to
        CHECK(chapter_512 > 5 * onlab_512);
    }

    TEST_CASE("bench refuses bad arguments")
    {
        for (const auto& args :
             std::vector<std::vector<std::string>>{{"bench", "--frames", "0"},
                                                   {"bench", "--dispatch", "magic"},
                                                   {"bench", "--scaling", "--lut-study"},
                                                   {"bench", "--models", "nope"}}) {
            const test::RunResult r = test::run_onlab(args);
            CHECK(r.exit_code == 2);
            CHECK(test::lines_of(r.err).size() == 1);
        }
    }
}
