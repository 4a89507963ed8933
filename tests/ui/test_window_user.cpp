// A user model (file:PATH) in a real window (CTest runs this suite under xvfb-run): its file and
// its includes hot-reloaded like glsl/, a good edit drawn, a broken one reported as PATH:LINE in
// the user's own file while the last good program keeps drawing.
#include <doctest/doctest.h>

#include <chrono>
#include <fstream>
#include <thread>

#include <OpenImageIO/imagebuf.h>

#include "support.h"

using namespace onlab;
using onlab::test::wait_for;
namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace {

// A Lambert surface times kGain, which an include defines: the include is what the tests edit.
void write_user_files(const fs::path& dir)
{
    fs::create_directories(dir / "lib");
    std::ofstream(dir / "user.glsl")
        << "#version 330 core\n#include \"lib/gain.glsl\"\n"
           "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
           "{\n    return kGain * rho * max(dot(n, l), 0.0) / 3.14159265;\n}\n";
    std::ofstream(dir / "lib/gain.glsl") << "const float kGain = 1.0;\n";
}

// `onlab window` in `dir` on the rows on-full (top half) and file:user.glsl (bottom half), the
// grid alone, in the background; returns once it is watching, with its stderr so far.
std::string start_window(const fs::path& dir)
{
    const std::string cmd = "cd '" + dir.string() +
                            "' && (timeout 120 '" ONLAB_EXE
                            "' window --size 480x320 --no-ui --models on-full,file:user.glsl "
                            "--exit-after-reload 6 --screenshot shot.png >out 2>err; "
                            "echo $? > rc.tmp; mv rc.tmp rc) &"; // whole when it appears
    REQUIRE(std::system(cmd.c_str()) == 0);
    REQUIRE_MESSAGE(
        wait_for([&] { return test::read_file(dir / "err").find("watching") != std::string::npos; },
                 60),
        test::read_file(dir / "err"));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    return test::read_file(dir / "err");
}

// The brightest red of the screenshot in its top and bottom halves.
std::pair<float, float> brightest_halves(const fs::path& shot_path)
{
    OIIO::ImageBuf shot(shot_path.string());
    REQUIRE(shot.read());
    float top = 0, bottom = 0, px[3];
    for (int y = 0; y < 320; y += 2)
        for (int x = 0; x < 480; x += 2) {
            shot.getpixel(x, y, px);
            (y < 160 ? top : bottom) = std::max(y < 160 ? top : bottom, px[0]);
        }
    return {top, bottom};
}

} // namespace

TEST_SUITE("window")
{
    TEST_CASE("a user model's include edited while the window runs is reloaded and drawn")
    {
        const test::TempDir dir("window_user_reload");
        write_user_files(dir.path());
        const std::string watching = start_window(dir.path());
        CHECK(watching.find(", user.glsl, lib/gain.glsl for changes") != std::string::npos);
        std::ofstream(dir / "lib/gain.glsl") << "const float kGain = 0.0;\n";
        REQUIRE(wait_for([&] { return fs::exists(dir / "rc"); }, 90));
        const std::string err = test::read_file(dir / "err");
        CAPTURE(err);
        CHECK(test::read_file(dir / "rc") == "0\n");
        CHECK(err.find("onlab window: shaders reloaded") != std::string::npos);
        // on-full still lit above; the user's row black now (the background, 0.04 linear, is
        // 0.22 in sRGB), where Lambert lit it before.
        const auto [top, bottom] = brightest_halves(dir / "shot.png");
        CHECK(top > 0.7f);
        CHECK(bottom < 0.3f);
    }

    TEST_CASE("a broken user file is reported as PATH:LINE, and the last good program draws on")
    {
        const test::TempDir dir("window_user_broken");
        write_user_files(dir.path());
        start_window(dir.path());
        std::ofstream(dir / "lib/gain.glsl", std::ios::app) << "this is not glsl\n";
        REQUIRE(wait_for([&] { return fs::exists(dir / "rc"); }, 90));
        const std::string err = test::read_file(dir / "err");
        CAPTURE(err);
        CHECK(test::read_file(dir / "rc") == "0\n");
        CHECK(err.find("onlab window: lib/gain.glsl:2:") != std::string::npos);
        const auto [top, bottom] = brightest_halves(dir / "shot.png");
        CHECK(top > 0.7f);
        CHECK(bottom > 0.7f); // the Lambert of the last good program
    }
}
