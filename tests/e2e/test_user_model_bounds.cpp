// User models (file:PATH) outside `onlab check` have check's bounds: in render, eval, compare,
// bench, albedo and stability a shader that blows up the compiler's memory, crashes the driver or
// runs too long is one line naming the bound or the signal and exit code 2 (never a silent 139),
// in bounded time, and nothing is written. Built-in models still run in onlab's own process. No
// entry is left in Mesa's on-disk shader cache. (The window's: tests/ui/test_window_bounds.cpp.)
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;
using test::kIsolateBoundsMemory;

namespace {

const char* const kSignature = "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n";

// 2^24 statements from 25 macros: more than the compiler can hold in 2 GiB (docs/check-safety.md:
// what such a file does unbounded).
std::string macro_bomb()
{
    std::string lines = "#version 330 core\n#define S0 x = x * 0.999 + sigma;\n";
    for (int i = 1; i <= 24; ++i)
        lines += "#define S" + std::to_string(i) + " S" + std::to_string(i - 1) + " S" +
                 std::to_string(i - 1) + "\n";
    return lines + kSignature + "{\n    float x = 0.0;\n    S24\n    return rho * x;\n}\n";
}

// `sigma+sigma+...`, 1 MB of it: Mesa's parser recurses once per term and overflows its stack
// (SIGSEGV); onlab used to exit 139 with nothing on stderr.
std::string driver_crash()
{
    std::string sum;
    for (int i = 0; i < 166000; ++i)
        sum += "sigma+";
    return std::string("#version 330 core\n") + kSignature + "{\n    return rho * (" + sum +
           "sigma);\n}\n";
}

const char* const kLambert = "{\n    return rho * max(dot(n, l), 0.0) / 3.14159265;\n}\n";

// A folder with the shader `name` holding `text`, and an out/ folder for what a command writes.
struct Tree {
    test::TempDir dir;
    fs::path shader;
    Tree(const std::string& test, const std::string& text) : dir(test), shader(dir / "user.glsl")
    {
        test::write_file(shader, text);
        fs::create_directories(dir / "out");
    }
    std::string model() const { return "file:" + shader.string(); }
    std::string out(const std::string& leaf) const { return (dir / "out" / leaf).string(); }
};

const char* const kCsv = "theta_i,theta_r,phi,sigma,rho\n0.5,0.3,0.2,0.1,0.8\n";

// `command` with the model and the options that make it write its files (and eval's stdin).
struct Invocation {
    std::vector<std::string> args;
    std::string input;
};
Invocation invocation(const std::string& command, const Tree& t)
{
    const std::string m = t.model();
    if (command == "render")
        return {{"render", "--size", "64x64", "--models", m, "--out", t.out("r.png"), "--report",
                 t.out("r.json")}};
    if (command == "eval")
        return {{"eval", "--backend", "gl", "--models", m}, kCsv};
    if (command == "compare")
        return {{"compare", "--backend", "gl", "--models", m}};
    if (command == "bench")
        return {{"bench", "--size", "64x64", "--frames", "2", "--dispatch", "per-model", "--models",
                 m, "--json", t.out("b.json"), "--markdown", t.out("b.md")}};
    if (command == "albedo")
        return {{"albedo", "--backend", "gl", "--models", m, "--sigmas", "0.5", "--angles", "0,1",
                 "--markdown", t.out("a.md")}};
    REQUIRE(command == "stability");
    return {{"stability", "--models", m, "--json", t.out("s.json"), "--markdown", t.out("s.md")}};
}

struct Timed {
    test::RunResult r;
    double seconds;
};
Timed run(const Invocation& call, const std::vector<std::string>& extra)
{
    std::vector<std::string> args = call.args;
    args.insert(args.end(), extra.begin(), extra.end());
    const auto start = std::chrono::steady_clock::now();
    test::RunResult r = test::run_onlab(args, call.input);
    return {r, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

// Exit code 2, one line "onlab: VERB file:PATH: ...WHAT...", nothing on stdout, no file in out/.
void check_bounded(const Tree& t, const Timed& run, const std::string& what)
{
    INFO("stderr: " << run.r.err.substr(0, 400));
    CHECK(run.r.exit_code == 2);
    CHECK(test::lines_of(run.r.err).size() == 1);
    CHECK(run.r.err.rfind("onlab: ", 0) == 0);
    CHECK(run.r.err.find(t.model()) != std::string::npos);
    CHECK(run.r.err.find(what) != std::string::npos);
    CHECK(run.r.out.empty());
    CHECK(fs::is_empty(t.dir / "out")); // the parent writes only what a child sent back whole
    CHECK(run.seconds < 120);           // generous: the point is that it ends
}

// The command on a memory bomb, then on a driver crash; and on a plain shader under the same
// bounds, which must pass (not the limit alone).
void check_command(const std::string& command)
{
    CAPTURE(command);
    if (kIsolateBoundsMemory) {
        const Tree bomb("bounds_bomb_" + command, macro_bomb());
        check_bounded(bomb, run(invocation(command, bomb), {"--memory-limit", "2G"}),
                      "ran out of memory (limit 2048 MiB, --memory-limit)");
    } else {
        MESSAGE("memory bomb skipped: a sanitizer's shadow memory is over any RLIMIT_AS");
    }
    const Tree crash("bounds_crash_" + command, driver_crash());
    check_bounded(crash, run(invocation(command, crash), {}), "the driver crashed (signal ");
    const Tree plain("bounds_plain_" + command,
                     std::string("#version 330 core\n") + kSignature + kLambert);
    const Timed ok = run(invocation(command, plain), {"--memory-limit", "2G"});
    CHECK_MESSAGE(ok.r.exit_code == 0, ok.r.err);
}

} // namespace

TEST_SUITE("user models' bounds outside check")
{
    TEST_CASE("render: a memory bomb and a driver crash are one line and exit 2")
    {
        check_command("render");
    }
    TEST_CASE("eval: a memory bomb and a driver crash are one line and exit 2")
    {
        check_command("eval");
    }
    TEST_CASE("compare: a memory bomb and a driver crash are one line and exit 2")
    {
        check_command("compare");
    }
    TEST_CASE("bench: a memory bomb and a driver crash are one line and exit 2")
    {
        check_command("bench");
    }
    TEST_CASE("albedo: a memory bomb and a driver crash are one line and exit 2")
    {
        check_command("albedo");
    }
    TEST_CASE("stability: a memory bomb and a driver crash are one line and exit 2")
    {
        check_command("stability");
    }

    TEST_CASE("--timeout bounds a user model's whole run, past --eval-timeout")
    {
        // A loop that never ends but at llvmpipe's cap, 65 535 iterations a pixel: each frame is
        // short of the per-frame --eval-timeout, the whole run far longer than 3 s.
        const Tree t("bounds_timeout",
                     test::read_file(test::source_dir() / "tests/data/user/untrusted/loop.glsl"));
        const std::vector<std::string> bounds = {"--eval-timeout", "1000", "--timeout", "3"};
        for (Invocation call : {invocation("render", t), invocation("bench", t)}) {
            CAPTURE(call.args[0]);
            call.args[2] = "1920x1080"; // --size
            if (call.args[0] == "bench")
                call.args[4] = "100000"; // --frames
            const Timed r = run(call, bounds);
            check_bounded(t, r, "no result after 3 s (--timeout)");
            CHECK(r.seconds < 60);
        }
    }

    TEST_CASE("a user model's sweep comes back whole from its child, a GIF and a sequence")
    {
        const Tree t("bounds_user_sweep",
                     std::string("#version 330 core\n") + kSignature + kLambert);
        const std::vector<std::string> grid = {
            "--size",   "96x64", "--no-labels", "--models", "lambert," + t.model(),
            "--sigmas", "0,1"};
        const auto render = [&](std::vector<std::string> args) {
            args.insert(args.begin(), "render");
            args.insert(args.end(), grid.begin(), grid.end());
            const test::RunResult r = test::run_onlab(args);
            CHECK_MESSAGE(r.exit_code == 0, r.err);
        };
        render({"--sweep", "light-theta=0:80:3", "--out", t.out("s.gif")});
        CHECK(test::subimages_of(t.out("s.gif")) == 3);
        render({"--sweep", "light-theta=0:80:3", "--out", t.out("f-%d.png")});
        const char* lights[] = {"0,135", "40,135", "80,135"};
        for (int k = 0; k < 3; ++k) {
            CAPTURE(k);
            const std::string one = t.out("one-" + std::to_string(k) + ".png");
            render({"--light", lights[k], "--out", one});
            const test::Comparison c = test::compare_images(
                t.out("f-" + std::to_string(k) + ".png"), one, t.out("diff.png"));
            CHECK_MESSAGE(c.ok, c.message);
        }
        CHECK(!fs::exists(t.out("f-3.png")));
        // A sequence's frames are held until the child is done: bounded as a GIF's are.
        const test::RunResult big =
            test::run_onlab({"render", "--size", "4000x4000", "--models", t.model(), "--sweep",
                             "sigma=0:1:10", "--out", t.out("big-%d.png")});
        CHECK(big.exit_code == 2);
        CHECK(big.err.find("too many to come back from a user model's child process") !=
              std::string::npos);
    }

    TEST_CASE("built-in models run in onlab's own process: --memory-limit binds no child there")
    {
        // 64 MiB is far below what onlab's libraries map: a child under it could not make a
        // context. Built-in models make none, so the render goes through.
        const test::TempDir dir("bounds_builtin");
        const test::RunResult r =
            test::run_onlab({"render", "--size", "64x64", "--models", "lambert", "--memory-limit",
                             "64M", "--out", (dir / "r.png").string()});
        CHECK_MESSAGE(r.exit_code == 0, r.err);
        CHECK(fs::exists(dir / "r.png"));
        if (!kIsolateBoundsMemory)
            return;
        const Tree t("bounds_builtin_user",
                     std::string("#version 330 core\n") + kSignature + kLambert);
        const test::RunResult user =
            test::run_onlab({"render", "--size", "64x64", "--models", t.model(), "--memory-limit",
                             "64M", "--out", t.out("r.png")});
        CHECK(user.exit_code == 2);
        CHECK(user.err.find("(limit 64 MiB, --memory-limit)") != std::string::npos);
    }

    TEST_CASE("a user model leaves nothing in Mesa's shader cache")
    {
        const Tree t("bounds_mesa_cache", std::string("#version 330 core\n") + kSignature +
                                              "{\n    return rho * 0.123456 * max(l.z, 0.0);\n}\n");
        const test::TempDir home("bounds_mesa_cache_home");
        const std::vector<std::string> env = {"HOME=" + home.path().string(),
                                              "XDG_CACHE_HOME=" + (home / ".cache").string()};
        const auto cache_files = [&] {
            int n = 0;
            for (const auto& e : fs::recursive_directory_iterator(home.path()))
                n += e.is_regular_file();
            return n;
        };
        const test::RunResult check =
            test::run_onlab({"check", t.shader.string(), "--no-cost"}, "", env);
        CHECK_MESSAGE(check.exit_code == 0, check.err);
        CHECK(cache_files() == 0);
        const test::RunResult render = test::run_onlab(
            {"render", "--size", "64x64", "--models", t.model(), "--out", t.out("r.png")}, "", env);
        CHECK_MESSAGE(render.exit_code == 0, render.err);
        CHECK(cache_files() == 0);
        // Not a cache that is off anyway: onlab's own shaders, in its own process, do use it.
        if (std::getenv("MESA_SHADER_CACHE_DISABLE") || std::getenv("MESA_GLSL_CACHE_DISABLE")) {
            MESSAGE("the cache is off in this environment: that it would fill is not shown");
            return;
        }
        const test::RunResult builtin = test::run_onlab(
            {"render", "--size", "64x64", "--models", "lambert", "--out", t.out("b.png")}, "", env);
        CHECK_MESSAGE(builtin.exit_code == 0, builtin.err);
        CHECK(cache_files() > 0);
    }
}
