// onlab bench as a user runs it: every figure present and sane. Timings are printed, never
// asserted (the machines are noisy); errors are asserted where a bound is stated.
#include <doctest/doctest.h>

#include <cstdio>

#include <nlohmann/json.hpp>

#include "base/format.h"
#include "studies/bench.h"
#include "studies/spirv.h"
#include "support.h"

using namespace onlab;
using json = nlohmann::json;

TEST_SUITE("bench")
{
    TEST_CASE("bench --grid draws that many spheres, and --timing-only skips every accuracy pass")
    {
        const test::TempDir dir("bench_grid");
        const test::RunResult r =
            test::run_onlab({"bench", "--size", "160x90", "--frames", "2", "--grid", "2x3",
                             "--timing-only", "--dispatch", "per-model", "--models", "lambert",
                             "--json", (dir / "b.json").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        CHECK(r.out.find("160x90, 6 spheres of one model") != std::string::npos);
        CHECK(r.err.find("bench: accuracy") == std::string::npos); // no accuracy pass ran
        const json j = json::parse(test::read_file(dir / "b.json"));
        CHECK(j["grid"] == json::array({2, 3}));
        REQUIRE(j["models"].size() == 2); // unlit and lambert
        for (const json& m : j["models"]) {
            CHECK(m["ms"].size() == 2);
            CHECK(m["grid_vs_own"].is_null());
            CHECK(m["vs_supersampled"].is_null());
        }
    }

    TEST_CASE("bench --grid: the frame measured holds that many spheres, not the default's")
    {
        // The silhouette pixels of the quality pass: the rims of the spheres drawn. At a fixed
        // screen, 8x8 spheres have 8 times the rim of one (radius an eighth, 64 of them).
        const auto silhouette = [](const std::string& grid) {
            const test::TempDir dir("bench_grid_" + grid);
            const test::RunResult r = test::run_onlab(
                {"bench", "--size", "160x160", "--frames", "1", "--grid", grid, "--dispatch",
                 "per-model", "--models", "lambert", "--json", (dir / "b.json").string()});
            REQUIRE_MESSAGE(r.exit_code == 0, r.err);
            const json j = json::parse(test::read_file(dir / "b.json"));
            return j["models"][1]["vs_supersampled"]["silhouette_pixels"].get<double>();
        };
        const double one = silhouette("1x1"), many = silhouette("8x8");
        CAPTURE(one);
        CAPTURE(many);
        CHECK(one > 0);
        CHECK(many > 4 * one);
        CHECK(many < 12 * one);
    }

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
        CHECK(j["grid"] == json::array({4, 6})); // the default: 24 spheres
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

    TEST_CASE(
        "bench --geometry both times the mesh beside the impostors, and the impostors lose no "
        "image quality against the 16x-supersampled frame")
    {
        const test::TempDir dir("bench_geometry");
        const test::RunResult r = test::run_onlab(
            {"bench", "--size", "480x270", "--frames", "3", "--models", "lambert,on-full",
             "--dispatch", "per-model", "--geometry", "both", "--json", (dir / "b.json").string(),
             "--markdown", (dir / "b.md").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const json j = json::parse(test::read_file(dir / "b.json"));
        REQUIRE(j["models"].size() == 6); // unlit, lambert, on-full through each geometry
        for (size_t k = 0; k < 3; ++k) {
            const json &impostor = j["models"][k], &mesh = j["models"][k + 3];
            CAPTURE(impostor["name"]);
            REQUIRE(impostor["geometry"] == "impostor");
            REQUIRE(mesh["geometry"] == "mesh");
            REQUIRE(mesh["name"] == impostor["name"]);
            const json &a = impostor["vs_supersampled"], &b = mesh["vs_supersampled"];
            REQUIRE(a.is_object());
            REQUIRE(b.is_object());
            CHECK(a["pixels"].get<double>() > 0.4 * 480 * 270);
            CHECK(a["silhouette_pixels"].get<double>() > 0);
            // Not worse anywhere: the worst pixel and the RMS, over the discs and their rims.
            for (const char* key : {"max", "rms", "silhouette_max", "silhouette_rms"}) {
                CAPTURE(key);
                CHECK(a[key].get<double>() <= b[key].get<double>());
            }
            // The exact normal: inside the rims, only RGBA16F's rounding and the pixel's
            // footprint (16 subsamples against its centre) remain.
            CHECK(a["rms"].get<double>() < 0.01);
        }
        const std::string md = test::read_file(dir / "b.md");
        CHECK(md.find("| lambert [mesh] |") != std::string::npos);
        CHECK(md.find("mesh / impostor") != std::string::npos);
    }

    TEST_CASE("the sign test counts the slower frames and gives the two-sided binomial p")
    {
        const std::vector<double> one(6, 1.0), two(6, 2.0);
        SignTest t = sign_test(two, one);
        CHECK(t.slower == 6);
        CHECK(t.frames == 6);
        CHECK(t.p == doctest::Approx(2.0 / 64));
        CHECK(t.slower_beyond_noise()); // 6 frames: the fewest that can
        t = sign_test({2, 2, 2, 2, 2}, {1, 1, 1, 1, 1});
        CHECK(t.p == doctest::Approx(2.0 / 32));
        CHECK_FALSE(t.slower_beyond_noise());
        t = sign_test(one, two); // faster beyond the noise is not slower
        CHECK(t.slower == 0);
        CHECK(t.p == doctest::Approx(2.0 / 64));
        CHECK_FALSE(t.slower_beyond_noise());
        t = sign_test({1, 2, 3}, {1, 1, 1}); // a tie says nothing
        CHECK(t.frames == 2);
        CHECK(t.p == doctest::Approx(0.5));
        // 27 of 30: 2 (1 + 30 + 435 + 4060) / 2^30
        std::vector<double> a(30, 2.0);
        for (int k = 0; k < 3; ++k)
            a[k] = 0.5;
        CHECK(sign_test(a, std::vector<double>(30, 1.0)).p == doctest::Approx(9052.0 / (1 << 30)));
        // Many frames: no overflow, no NaN.
        std::vector<double> up(3000), down(3000, 0.0);
        for (size_t k = 0; k < up.size(); ++k)
            up[k] = k % 2 ? 1.0 : -1.0;
        CHECK(sign_test(up, down).p == doctest::Approx(1.0).epsilon(0.05));
        CHECK(sign_test(std::vector<double>(3000, 1.0), down).p < 1e-300);
        // The verdict the JSON carries: at the level, the majority's side.
        CHECK(std::string(sign_test(two, one).verdict()) == "slower");
        CHECK(std::string(sign_test(one, two).verdict()) == "faster");
        CHECK(sign_test(one, two).faster_beyond_noise());
        CHECK(std::string(sign_test({2, 2, 2, 2, 2}, {1, 1, 1, 1, 1}).verdict()) == "same");
    }

    TEST_CASE("the interquartile range is the sorted sample's ranks 3n/4 less n/4")
    {
        CHECK(interquartile_range({}) == 0);
        CHECK(interquartile_range({5}) == 0);
        CHECK(interquartile_range({8, 1, 4, 2, 7, 3, 6, 5}) == 7 - 3);
        CHECK(interquartile_range({1, 2, 3}) == 3 - 1);
    }

    TEST_CASE("bench at a size too small to time says so and leaves unmeasured figures empty")
    {
        const test::TempDir dir("bench_tiny");
        const test::RunResult r = test::run_onlab(
            {"bench", "--size", "64x64", "--frames", "2", "--models", "on-full", "--dispatch",
             "both", "--json", (dir / "b.json").string(), "--markdown", (dir / "b.md").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const json j = json::parse(test::read_file(dir / "b.json"));
        REQUIRE(j["models"].size() == 6);
        CHECK(j["models"][0]["shading_ms"] == 0.0); // the floor itself
        for (size_t k = 0; k < j["models"].size(); ++k) {
            const json& m = j["models"][k];
            CAPTURE(m["name"]);
            CAPTURE(m["dispatch"]);
            // Two frames: no sign test can tell a difference from the noise.
            if (k > 0)
                CHECK(m["shading_ms"].is_null());
            CHECK(m["shading_ratio_to_lambert"].is_null());
            CHECK(m["shading_test"]["p"].get<double>() >= 0.5);
            CHECK(m["shading_test"]["verdict"] == "same");
            // Against every other row of the run, by its label; never against itself.
            CHECK(m["sign_tests"].size() == j["models"].size() - 1);
            CHECK_FALSE(m["sign_tests"].contains(m["label"].get<std::string>()));
            CHECK(m["sign_tests"].contains(k == 0 ? "lambert" : "unlit"));
            CHECK(m["label"] == m["name"].get<std::string>() +
                                    (m["dispatch"] == "uniform switch" ? " [uniform switch]" : ""));
            CHECK(m["err_vs_on_full_max"].is_number()); // the grid's, for both designs
            // The frame pass reads back the main design only.
            const bool uniform = m["dispatch"] == "uniform switch";
            CHECK(m["frame_vs_own"].is_null() == uniform);
            CHECK(m["frame_vs_on_full"].is_null() == uniform);
        }
        // The table: the note in every shading cell after the floor's, no negative figure, and
        // "-" for the uniform switch's frame errors.
        const std::string md = test::read_file(dir / "b.md");
        int rows = 0;
        for (const std::string& line : test::lines_of(md)) {
            if (line.rfind("Worst inputs", 0) == 0)
                break; // the main table is over (the quality table follows)
            if (line.rfind("| ", 0) != 0 || line.find("---") != std::string::npos ||
                line.rfind("| model", 0) == 0)
                continue;
            std::vector<std::string> cells;
            for (size_t a = 1, b; (b = line.find(" |", a)) != std::string::npos; a = b + 2)
                cells.push_back(line.substr(a + 1, b - a - 1));
            REQUIRE(cells.size() == 15);
            CAPTURE(line);
            ++rows;
            for (const std::string& c : cells)
                CHECK((c.rfind("-", 0) != 0 || c == "-")); // no "-0.55"
            CHECK(cells[6] == "not measurable at this size");
            if (cells[0] != "unlit")
                CHECK(cells[5] == "not measurable at this size");
            if (cells[0].find("[uniform switch]") != std::string::npos)
                for (int c : {11, 12, 13})
                    CHECK(cells[c] == "-");
        }
        CHECK(rows == 6);
    }

    TEST_CASE("a bench run long enough to time prints its shading figures")
    {
        // Single-sampled, so that on-simple+lut's shading is over half the floor's frame: the
        // sign test needs it slower in 15 of the 20 pairs, which a loaded machine still gives.
        const test::TempDir dir("bench_normal");
        const test::RunResult r =
            test::run_onlab({"bench", "--size", "1280x720", "--samples", "1", "--frames", "20",
                             "--models", "on-simple+lut", "--dispatch", "per-model", "--json",
                             (dir / "b.json").string(), "--markdown", (dir / "b.md").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const json j = json::parse(test::read_file(dir / "b.json"));
        REQUIRE(j["models"].size() == 3);
        const json& lut = j["models"][2];
        REQUIRE(lut["name"] == "on-simple+lut");
        CAPTURE(lut["shading_test"].dump());
        REQUIRE(lut["shading_ms"].is_number());
        CHECK(lut["shading_ms"].get<double>() > 0);
        CHECK(lut["shading_ms"].get<double>() ==
              doctest::Approx(lut["ms_median"].get<double>() -
                              j["models"][0]["ms_median"].get<double>()));
        if (j["models"][1]["shading_ms"].is_number())
            CHECK(lut["shading_ratio_to_lambert"].get<double>() > 1);
        const std::string cell = format_text("| %.2f |", lut["shading_ms"].get<double>());
        CHECK(test::read_file(dir / "b.md").find(cell) != std::string::npos);
#if !defined(__SANITIZE_ADDRESS__) // ASan's allocator is its own, and ignores mallopt
        // The timed frames fault no pages in: glibc keeps the heap Mesa frees after each frame
        // (studies/timing.h's time_interleaved says why).
        CHECK(j["page_faults_per_frame"].get<double>() < 50);
#endif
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
        // Each timed item against every other of its row, and on-full's spread over lambert's.
        for (const json& row : s["resolution"]) {
            CHECK(row["sign_tests"]["on-full"]["lambert"]["frames"].get<int>() <= 1);
            CHECK(row["on_full_x_lambert_iqr"].get<double>() == 0); // one frame: no spread
        }
        CHECK(s["sphere_count"][0]["sign_tests"]["on-full as tiles"].size() == 4);

        r = test::run_onlab(
            {"bench", "--lut-study", "--frames", "1", "--json", (dir / "l.json").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const json l = json::parse(test::read_file(dir / "l.json"));
        REQUIRE(l["tables"].size() == 80);
        for (const json& t : l["tables"]) {
            CHECK(t["vs_on_simple"]["verdict"] == "same"); // one frame cannot tell
            CHECK(t["vs_linear"].is_null() == (t["filter"] == "linear"));
        }
        CHECK(l["full_model"]["forms"][0]["vs_arithmetic"].is_null());
        CHECK(l["full_model"]["forms"][1]["vs_arithmetic"]["frames"].get<int>() <= 1);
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
        // The full model: arithmetic, 4 sizes x 2 formats of the 2D table, 3 x 2 of the 3D one.
        const json& forms = l["full_model"]["forms"];
        REQUIRE(forms.size() == 15);
        CHECK(forms[0]["bytes"] == 0);
        CHECK(forms[0]["err_away_max"] < 1e-5);
        for (const json& f : forms) {
            CAPTURE(f["form"]);
            CHECK(f["ms"].size() == 1);
            if (f["size"] == 256 && f["format"] == "RGBA32F") {
                CHECK(f["bytes"] == 256 * 256 * 16);
                CHECK(f["err_away_max"] <= 2.5e-3);
            }
            if (f["size"] == 128 && f["format"] == "RG16F") {
                CHECK(f["bytes"] == 128 * 128 * 128 * 4); // 8 MiB: the chapter's 4 MiB, twice
                // The 3D GLSL path samples what it should: near on-full, if less near than 2D.
                CHECK(f["err_away_max"] < 0.02);
                CHECK(f["err_away_max"] > forms[5]["err_away_max"]); // 256^2 RGBA32F
            }
            CHECK(f["err_grazing_max"] < 0.5); // finite: a NaN or Inf would count as infinite
        }
        CHECK(forms[5]["size"] == 256);
    }

    TEST_CASE("bench refuses bad arguments")
    {
        for (const auto& args :
             std::vector<std::vector<std::string>>{{"bench", "--frames", "0"},
                                                   {"bench", "--dispatch", "magic"},
                                                   {"bench", "--geometry", "voxels"},
                                                   {"bench", "--format", "rgb8"},
                                                   {"bench", "--scaling", "--lut-study"},
                                                   {"bench", "--models", "nope"}}) {
            const test::RunResult r = test::run_onlab(args);
            CHECK(r.exit_code == 2);
            CHECK(test::lines_of(r.err).size() == 1);
        }
    }
}
