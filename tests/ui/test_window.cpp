// The windowed demo in a real window (CTest runs this suite under xvfb-run): the same image as the
// headless renderer, the panels collapsed on a small window, hot reload of a broken shader without
// a crash, resizing, and bad input.
#include <doctest/doctest.h>

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <thread>

#include <OpenImageIO/imagebuf.h>

#include <nlohmann/json.hpp>

#include "support.h"

using namespace onlab;
using onlab::test::wait_for;
namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace {

} // namespace

TEST_SUITE("window")
{
    TEST_CASE("the window's --no-ui screenshot matches the headless render of the same settings")
    {
        REQUIRE_MESSAGE(std::getenv("DISPLAY"), "run under xvfb-run (ctest does)");
        const test::TempDir dir("window_match");
        const std::vector<std::string> grid = {"--size", "640x360", "--models",
                                               "lambert,on-full,on-simple+lut,chapter-full"};
        std::vector<std::string> w = {"window",  "--frames",     "3",
                                      "--no-ui", "--screenshot", (dir / "window.png").string()};
        std::vector<std::string> r = {"render", "--no-labels", "--out",
                                      (dir / "render.png").string()};
        w.insert(w.end(), grid.begin(), grid.end());
        r.insert(r.end(), grid.begin(), grid.end());
        const test::RunResult wr = test::run_onlab(w), rr = test::run_onlab(r);
        REQUIRE_MESSAGE(wr.exit_code == 0, wr.err);
        REQUIRE_MESSAGE(rr.exit_code == 0, rr.err);
        const test::Comparison c =
            test::compare_images(dir / "window.png", dir / "render.png", dir / "diff.png");
        MESSAGE(c.message);
        CHECK(c.ok);
    }

    TEST_CASE("with controls the window draws and captures its whole framebuffer")
    {
        const test::TempDir dir("window_ui");
        const test::RunResult r = test::run_onlab({"window", "--frames", "4", "--size", "800x500",
                                                   "--screenshot", (dir / "ui.png").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        OIIO::ImageBuf img((dir / "ui.png").string());
        REQUIRE(img.read());
        CHECK(img.spec().width == 800);
        CHECK(img.spec().height == 500);
    }

    TEST_CASE("a small window collapses its panels to title bars and leaves the grid its room")
    {
        // At 480x270 the panels, open, would cover x from 10 to 390. Collapsed, they keep a
        // 130 px column and the grid's lit spheres fill the rest.
        const test::TempDir dir("window_small");
        const test::RunResult r = test::run_onlab({"window", "--frames", "5", "--size", "480x270",
                                                   "--screenshot", (dir / "s.png").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        OIIO::ImageBuf shot((dir / "s.png").string());
        REQUIRE(shot.read());
        int lit = 0, lit_in_column = 0;
        float px[3];
        for (int y = 0; y < 270; ++y)
            for (int x = 0; x < 480; ++x) {
                shot.getpixel(x, y, px);
                if (px[0] > 0.6f && px[1] > 0.6f) {
                    lit += x >= 140 && x < 390;
                    lit_in_column += x < 130 && y > 60; // below the two title bars
                }
            }
        CHECK(lit > 3000);
        CHECK(lit_in_column == 0);
    }

    TEST_CASE(
        "a broken shader saved while the window runs is reported, and the window keeps drawing")
    {
        const test::TempDir dir("window_reload");
        fs::copy(test::glsl_dir(), dir / "glsl", fs::copy_options::recursive);
        const std::string cmd = "cd '" + dir.path().string() +
                                "' && (timeout 120 '" ONLAB_EXE
                                "' window --size 800x450 --glsl-dir glsl --exit-after-reload 10 "
                                "--screenshot shot.png >out 2>err; echo $? > rc.tmp; "
                                "mv rc.tmp rc) &"; // whole when it appears
        REQUIRE(std::system(cmd.c_str()) == 0);
        REQUIRE_MESSAGE(
            wait_for(
                [&] { return test::read_file(dir / "err").find("watching") != std::string::npos; },
                60),
            test::read_file(dir / "err"));
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        const fs::path brdf = dir / "glsl/brdf/oren_nayar.glsl";
        const size_t broken_line = test::lines_of(test::read_file(brdf)).size() + 1;
        std::ofstream(brdf, std::ios::app) << "this is not glsl\n";
        REQUIRE(wait_for([&] { return fs::exists(dir / "rc"); }, 90));
        const std::string err = test::read_file(dir / "err");
        CAPTURE(err);
        CHECK(test::read_file(dir / "rc") == "0\n");
        CHECK(err.find("onlab window: glsl/brdf/oren_nayar.glsl:" + std::to_string(broken_line) +
                       ":") != std::string::npos);
        // The last good programs kept drawing: the screenshot after the failed reload shows lit
        // spheres in the right half of the window, which the controls do not cover.
        OIIO::ImageBuf shot((dir / "shot.png").string());
        REQUIRE(shot.read());
        float brightest = 0, px[3];
        for (int y = 0; y < 450; y += 3)
            for (int x = 420; x < 800; x += 3) {
                shot.getpixel(x, y, px);
                brightest = std::max(brightest, px[0]);
            }
        CHECK(brightest > 0.7f);
    }

    TEST_CASE("a window at rest draws nothing and prints the CPU it used, from getrusage")
    {
        // The redraw is on change only: with no input, no shader change and no resize, not one
        // frame is drawn while it rests (a count, not a time: it cannot flake).
        const test::RunResult r =
            test::run_onlab({"window", "--size", "640x360", "--idle-seconds", "1.5"});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        CAPTURE(r.err);
        CHECK(r.err.find("onlab window: at rest ") != std::string::npos);
        CHECK(r.err.find("of one core over 1.") != std::string::npos);
        CHECK(r.err.find("; 0 frames drawn meanwhile)") != std::string::npos);
    }

    TEST_CASE("--move-light redraws every frame and prints the median and p95 frame times, and "
              "--resources prints the GL objects and RSS, the same objects at both ends")
    {
        const test::RunResult r = test::run_onlab(
            {"window", "--size", "640x360", "--frames", "12", "--move-light", "--resources"});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        CAPTURE(r.err);
        CHECK(r.err.find("frames with the light moving every frame, 640x360, controls shown: "
                         "median ") != std::string::npos);
        CHECK(r.err.find(" ms, p95 ") != std::string::npos);
        std::vector<long> objects;
        for (const std::string& line : test::lines_of(r.err))
            if (line.find(" live GL objects, RSS ") != std::string::npos)
                objects.push_back(std::stol(line.substr(line.rfind(": ") + 2)));
        REQUIRE(objects.size() == 2); // frame 1 and frame 12
        CHECK(objects[0] > 0);
        CHECK(objects[0] == objects[1]);
    }

    TEST_CASE("resizing changes the framebuffer size without errors")
    {
        const test::TempDir dir("window_resize");
        const test::RunResult r =
            test::run_onlab({"window", "--size", "640x360", "--frames", "12", "--resize", "400x300",
                             "--no-ui", "--screenshot", (dir / "r.png").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        OIIO::ImageBuf img((dir / "r.png").string());
        REQUIRE(img.read());
        CHECK(img.spec().width == 400);
        CHECK(img.spec().height == 300);
        // ... and the renderer drew at the new size: the grid laid out for 400x300, as render does
        const test::RunResult rr = test::run_onlab(
            {"render", "--no-labels", "--size", "400x300", "--out", (dir / "h.png").string()});
        REQUIRE_MESSAGE(rr.exit_code == 0, rr.err);
        const test::Comparison c =
            test::compare_images(dir / "r.png", dir / "h.png", dir / "d.png");
        MESSAGE(c.message);
        CHECK(c.ok);
    }

    TEST_CASE("window --scene and --report: the moon preset needs one program and no texture")
    {
        const test::TempDir dir("window_scene");
        const test::RunResult r =
            test::run_onlab({"window", "--frames", "2", "--no-ui", "--size", "320x180", "--scene",
                             (test::source_dir() / "scenes/moon.json").string(), "--report",
                             (dir / "r.json").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const nlohmann::json report = nlohmann::json::parse(test::read_file(dir / "r.json"));
        REQUIRE(report["programs"].size() == 1); // the moon scene is on-full only
        CHECK(report["programs"][0]["defines"] ==
              nlohmann::json::array({"ONLAB_IMPOSTOR", "ONLAB_MODEL 1", "ONLAB_USE_LUT 0"}));
        CHECK(report["textures"].empty());
    }

    TEST_CASE("no display, or a context below 3.3, gets one line and exit code 2")
    {
        for (const auto& env : std::vector<std::vector<std::string>>{
                 {"-u", "DISPLAY"}, {"MESA_GL_VERSION_OVERRIDE=3.0"}}) {
            const test::RunResult r = test::run_onlab({"window", "--frames", "2"}, "", env);
            CAPTURE(r.err);
            CHECK(r.exit_code == 2);
            CHECK(test::lines_of(r.err).size() == 1);
            CHECK(r.err.rfind("onlab: cannot", 0) == 0);
        }
        const test::RunResult r = test::run_onlab({"window", "--screenshot", "x.png"});
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("--screenshot needs --frames") != std::string::npos);
    }
}
