// The window on a user model (file:PATH) has the bounds of `onlab check` but its deadline: a
// shader that blows up the compiler's memory or crashes the driver is one line and exit code 2,
// never a silent 139, and no screenshot is written; a good one still draws and screenshots.
// (CTest runs this suite under xvfb-run; the other commands: tests/e2e/test_user_model_bounds.cpp.)
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;
using test::kIsolateBoundsMemory;

namespace {

const char* const kSignature = "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n";

struct Window {
    test::RunResult r;
    double seconds;
    bool shot;
};

// `onlab window` for 3 frames on file:user.glsl holding `text`, with `extra` options.
Window window_on(const std::string& name, const std::string& text,
                 const std::vector<std::string>& extra = {})
{
    const test::TempDir dir(name);
    test::write_file(dir / "user.glsl", text);
    std::vector<std::string> args = {"window",
                                     "--frames",
                                     "3",
                                     "--no-ui",
                                     "--size",
                                     "320x200",
                                     "--models",
                                     "on-full,file:" + (dir / "user.glsl").string(),
                                     "--screenshot",
                                     (dir / "shot.png").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto start = std::chrono::steady_clock::now();
    const test::RunResult r = test::run_onlab(args);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return {r, s, fs::exists(dir / "shot.png")};
}

void check_bounded(const Window& w, const std::string& what)
{
    INFO("stderr: " << w.r.err.substr(0, 400));
    CHECK(w.r.exit_code == 2);
    CHECK(test::lines_of(w.r.err).size() == 1);
    CHECK(w.r.err.rfind("onlab: drawing file:", 0) == 0);
    CHECK(w.r.err.find(what) != std::string::npos);
    CHECK(!w.shot);
    CHECK(w.seconds < 120); // generous: the point is that it ends
}

} // namespace

TEST_SUITE("window: a user model's bounds")
{
    TEST_CASE("a memory bomb in a window's user model is one line and exit 2")
    {
        if (!kIsolateBoundsMemory) {
            MESSAGE("skipped: a sanitizer's shadow memory is over any RLIMIT_AS");
            return;
        }
        std::string text = "#version 330 core\n#define S0 x = x * 0.999 + sigma;\n";
        for (int i = 1; i <= 24; ++i)
            text += "#define S" + std::to_string(i) + " S" + std::to_string(i - 1) + " S" +
                    std::to_string(i - 1) + "\n";
        text +=
            std::string(kSignature) + "{\n    float x = 0.0;\n    S24\n    return rho * x;\n}\n";
        check_bounded(window_on("window_bomb", text, {"--memory-limit", "2G"}),
                      "ran out of memory (limit 2048 MiB, --memory-limit)");
    }

    TEST_CASE("a driver crash in a window's user model is one line naming the signal, exit 2")
    {
        std::string sum;
        for (int i = 0; i < 166000; ++i)
            sum += "sigma+";
        check_bounded(window_on("window_crash", std::string("#version 330 core\n") + kSignature +
                                                    "{\n    return rho * (" + sum + "sigma);\n}\n"),
                      "the driver crashed (signal ");
    }

    TEST_CASE("a good user model's window, in its child, draws and writes its screenshot")
    {
        const Window w = window_on("window_user_ok",
                                   std::string("#version 330 core\n") + kSignature +
                                       "{\n    return rho * max(dot(n, l), 0.0) / 3.14159265;\n}\n",
                                   {"--memory-limit", "2G"});
        CHECK_MESSAGE(w.r.exit_code == 0, w.r.err);
        CHECK(w.shot);
        // --memory-limit, but no --timeout: a window is not ended after N seconds.
        const test::RunResult r = test::run_onlab({"window", "--timeout", "5"});
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("--timeout") != std::string::npos);
    }
}
