// file:PATH rows in render and bench as a user runs them: the image and --report's user
// programs with their params, bench's user row with its figures, and each refusal (the
// difference view, a bad --param, a missing file) one line, exit code 2, nothing written.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "support.h"
#include "user_shader_support.h"

using namespace onlab;
namespace fs = std::filesystem;
using test::check_refusal;
using test::user_data_file;
using json = nlohmann::json;

namespace {

// "#version 330 core" and macros S0..Sk, Sk expanding to 2^k statements (x = x * 0.999 + sigma;):
// a loop unrolled by hand, as a shader generator would write it.
std::string unrolled(int k)
{
    std::string text = "#version 330 core\n#define S0 x = x * 0.999 + sigma;\n";
    for (int i = 1; i <= k; ++i)
        text += "#define S" + std::to_string(i) + " S" + std::to_string(i - 1) + " S" +
                std::to_string(i - 1) + "\n";
    return text;
}

} // namespace

TEST_SUITE("user shaders")
{
    TEST_CASE("render --models with file: rows and --param: --report lists each user program")
    {
        const test::TempDir dir("e2e_user_render");
        const std::string gain = "file:" + user_data_file("render/gain.glsl");
        const std::string copy = "file:" + user_data_file("on-full.glsl");
        const test::RunResult r = test::run_onlab(
            {"render", "--size", "320x200", "--models", "on-full," + copy + "," + gain, "--param",
             "gain=0.5", "--out", (dir / "u.png").string(), "--report", (dir / "r.json").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        CHECK(fs::exists(dir / "u.png"));
        const json j = json::parse(test::read_file(dir / "r.json"));
        REQUIRE(j["programs"].size() == 3);
        CHECK(j["programs"][1]["name"] == copy);
        CHECK(j["programs"][2]["name"] == gain);
        REQUIRE(j["user_programs"].size() == 2);
        const json& g = j["user_programs"][1];
        CHECK(g["model"] == gain);
        CHECK(g["files"] == json::array({user_data_file("render/gain.glsl")}));
        REQUIRE(g["params"].size() == 1);
        CHECK(g["params"][0]["name"] == "gain");
        CHECK(g["params"][0]["value"] == 0.5);
        CHECK(g["params"][0]["given"] == true);
        CHECK(g["params"][0]["range"] == json::array({0.0, 2.0}));
        CHECK(g["params"][0]["declared"] == user_data_file("render/gain.glsl") + ":4");
        CHECK(j["user_programs"][0]["params"].empty());
        CHECK(j["user_programs"][0]["files"].size() == 2); // on-full.glsl and lib/oren_nayar.glsl
        // Draws and instances as for the built-ins: one instanced draw of six spheres each.
        REQUIRE(j["draws"].size() == 3);
        CHECK(j["draws"][2]["program"] == gain);
        CHECK(j["draws"][2]["instances"] == 6);
        // A built-in report has no user_programs key at all.
        const test::RunResult b =
            test::run_onlab({"render", "--size", "64x64", "--out", (dir / "b.png").string(),
                             "--report", (dir / "b.json").string()});
        REQUIRE_MESSAGE(b.exit_code == 0, b.err);
        CHECK_FALSE(json::parse(test::read_file(dir / "b.json")).contains("user_programs"));
    }

    TEST_CASE("bench with a user row: its cost, SPIR-V and error against on-full")
    {
        const test::TempDir dir("e2e_user_bench");
        const std::string copy = "file:" + user_data_file("on-full.glsl");
        const test::RunResult r =
            test::run_onlab({"bench", "--size", "160x90", "--frames", "2", "--models",
                             "on-full," + copy, "--dispatch", "both", "--json",
                             (dir / "b.json").string(), "--markdown", (dir / "b.md").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const json j = json::parse(test::read_file(dir / "b.json"));
        REQUIRE(j["models"].size() == 8); // unlit, lambert, on-full, the copy; twice
        const json &builtin = j["models"][2], &user = j["models"][3];
        REQUIRE(user["name"] == copy);
        CHECK(user["ratio_to_lambert"].get<double>() > 0);
        // The copy is on-full's GLSL: on-full's bound against on-full (1e-5), over the dense
        // grid through the GL evaluator and over the frame's pixels.
        CHECK(user["err_vs_on_full_max"].get<double>() <= 1e-5);
        CHECK(user["frame_vs_on_full"]["max"].get<double>() <= 1e-5);
        CHECK(user["frame_vs_on_full"]["count"] == builtin["frame_vs_on_full"]["count"]);
        // No double reference of its own, no CPU frame to compare with.
        CHECK(user["err_vs_own_max"].is_null());
        CHECK(user["frame_vs_own"].is_null());
        CHECK(user["vs_supersampled"].is_null());
        if (!builtin["instructions"].is_null()) { // glslang and spirv-tools are installed
            REQUIRE(user["instructions"].is_number());
            CHECK(user["instructions"].get<int>() > 10);
            // The uniform-switch row of a user model is its own program again.
            CHECK(j["models"][7]["instructions"] == user["instructions"]);
        }
        CHECK(test::read_file(dir / "b.md")
                  .find("| " + copy +
                        " [uniform switch: its own "
                        "program] |") != std::string::npos);
    }

    TEST_CASE("render, window and bench refuse a bad user row in one line, exit 2, no output")
    {
        const test::TempDir dir("e2e_user_refusals");
        const std::string out = (dir / "x.png").string();
        const std::string copy = "file:" + user_data_file("on-full.glsl");
        const std::string gain = "file:" + user_data_file("render/gain.glsl");
        check_refusal(test::run_onlab({"render", "--out", out, "--models", "lambert," + copy,
                                       "--difference", "1"}),
                      "difference row 1: " + copy +
                          " in a difference row: the difference view "
                          "compiles the reference into the row's program");
        check_refusal(test::run_onlab({"render", "--out", out, "--models", "lambert",
                                       "--difference", "0", "--reference", copy}),
                      copy + " as the reference");
        check_refusal(
            test::run_onlab({"render", "--out", out, "--models", gain, "--param", "gain=3"}),
            "--param gain=3: outside [0, 2]");
        check_refusal(
            test::run_onlab({"render", "--out", out, "--models", gain, "--param", "gian=1"}),
            "--param gian: unknown");
        check_refusal(test::run_onlab({"render", "--out", out, "--models",
                                       "file:" + (dir / "missing.glsl").string()}),
                      "missing.glsl: cannot open");
        CHECK_FALSE(fs::exists(out));
        // The window refuses before it opens one (no display needed for that).
        check_refusal(test::run_onlab({"window", "--models", copy, "--difference", "0"}),
                      "in a difference row");
        check_refusal(test::run_onlab({"bench", "--models", gain, "--param", "gain=-1", "--json",
                                       (dir / "b.json").string()}),
                      "--param gain=-1: outside [0, 2]");
        CHECK_FALSE(fs::exists(dir / "b.json"));
    }

    TEST_CASE("a user program past --compile-timeout or a frame past --eval-timeout: one line, "
              "exit 2, nothing written")
    {
        // Each trigger is work that cannot finish within its bound by orders of magnitude: the
        // Watchdog is how a shader that runs for ever is stopped (llvmpipe has no GPU watchdog).
        const test::TempDir dir("e2e_user_watchdog");
        const std::string out = (dir / "x.png").string();
        // The frame: llvmpipe ends every loop after 65535 iterations (untrusted/loop.glsl's
        // endless loop returns (sigma + 1 + 65535) rho), so each pixel runs 65535 iterations of
        // 2^10 statements: at 256x256, a frame orders of magnitude past the 1 s bound.
        test::write_file(dir / "heavy.glsl",
                         unrolled(10) +
                             "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n{\n"
                             "    float x = sigma + 1.0;\n    while (x > 0.0) {\n        S10\n"
                             "    }\n    return rho * x;\n}\n");
        const std::string heavy = "file:" + (dir / "heavy.glsl").string();
        check_refusal(test::run_onlab({"render", "--size", "256x256", "--models", heavy,
                                       "--eval-timeout", "1", "--out", out}),
                      heavy + ": one frame took over 1 s (--eval-timeout)");
        // The compile: 2^16 statements written out by the preprocessor, which llvmpipe's front end
        // (glCompileShader, glLinkProgram: its LLVM code generation waits for the first draw,
        // under --eval-timeout) takes orders of magnitude past the 0.5 s bound on, if it finishes
        // at all: the bound ends it first.
        test::write_file(dir / "unroll.glsl",
                         unrolled(16) +
                             "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n{\n"
                             "    float x = 0.0;\n    S16\n    return rho * x;\n}\n");
        const std::string big = "file:" + (dir / "unroll.glsl").string();
        check_refusal(test::run_onlab({"render", "--size", "16x16", "--models", big,
                                       "--compile-timeout", "0.5", "--out", out}),
                      big + ": compiling and linking took over 0.5 s (--compile-timeout)");
        CHECK_FALSE(fs::exists(out));
        // Not the options alone: they let a plain user model through (bounds far above its
        // milliseconds, not to time it).
        const test::RunResult plain = test::run_onlab(
            {"render", "--size", "16x16", "--models", "file:" + user_data_file("on-full.glsl"),
             "--compile-timeout", "60", "--eval-timeout", "20", "--out", out});
        CHECK_MESSAGE(plain.exit_code == 0, plain.err);
    }
}
