// The window's shortcuts pressed on a real keyboard: X key events from the XTest extension of the
// virtual X server (CTest runs this suite under xvfb-run) travel through GLFW and its key codes'
// translation into onlab's keys, and come out as screenshots, a moved light, the LUT switch and
// quitting, the presets, the help, the hidden controls and the difference rows; a key pressed while
// ImGui holds the mouse (WantCaptureKeyboard) is no shortcut; a key whose new programs do not
// compile (a shader broken while the window runs) is undone, the last good scene drawn on.
#include <doctest/doctest.h>

#include <dlfcn.h>
#include <signal.h>

#include <X11/keysym.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <utility>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <nlohmann/json.hpp>

#include "support.h"

using namespace onlab;
using onlab::test::wait_for;
namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace {

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

// A keyboard and mouse on $DISPLAY through XTest. libX11 and libXtst are loaded at run time: the
// test executable links neither, and XTest's header comes only with libxtst-dev.
class FakeInput {
  public:
    FakeInput()
    {
        x11_ = dlopen("libX11.so.6", RTLD_NOW | RTLD_LOCAL);
        xtst_ = dlopen("libXtst.so.6", RTLD_NOW | RTLD_LOCAL);
        if (x11_ == nullptr || xtst_ == nullptr)
            return;
        load(x11_, "XOpenDisplay", open_);
        load(x11_, "XCloseDisplay", close_);
        load(x11_, "XSync", sync_);
        load(x11_, "XKeysymToKeycode", keycode_);
        load(xtst_, "XTestFakeKeyEvent", key_);
        load(xtst_, "XTestFakeButtonEvent", button_);
        load(xtst_, "XTestFakeMotionEvent", motion_);
        load(xtst_, "XTestQueryExtension", query_);
        if (!(open_ && close_ && sync_ && keycode_ && key_ && button_ && motion_ && query_))
            return;
        display_ = open_(nullptr);
        int event_base, error_base, major, minor;
        if (display_ != nullptr && !query_(display_, &event_base, &error_base, &major, &minor)) {
            close_(display_);
            display_ = nullptr;
        }
    }
    ~FakeInput()
    {
        if (display_ != nullptr)
            close_(display_);
        if (xtst_ != nullptr)
            dlclose(xtst_);
        if (x11_ != nullptr)
            dlclose(x11_);
    }
    FakeInput(const FakeInput&) = delete;
    FakeInput& operator=(const FakeInput&) = delete;

    bool ok() const { return display_ != nullptr; }

    // Press, hold for `ms`, release: short enough that the X server does not repeat the key.
    void tap(unsigned long keysym, int ms = 60)
    {
        key(keysym, true);
        sleep_ms(ms);
        key(keysym, false);
    }
    void key(unsigned long keysym, bool down)
    {
        key_(display_, keycode_(display_, keysym), down, 0);
        sync_(display_, 0);
    }
    void button(unsigned int b, bool down)
    {
        button_(display_, b, down, 0);
        sync_(display_, 0);
    }
    // Without a window manager GLFW's window sits at the root's origin: these are its pixels.
    void move(int x, int y)
    {
        motion_(display_, -1, x, y, 0); // -1: the pointer's screen
        sync_(display_, 0);
    }

  private:
    template <typename F> static void load(void* lib, const char* name, F& f)
    {
        f = reinterpret_cast<F>(dlsym(lib, name));
    }

    void* x11_ = nullptr;
    void* xtst_ = nullptr;
    void* display_ = nullptr;
    void* (*open_)(const char*) = nullptr;
    int (*close_)(void*) = nullptr;
    int (*sync_)(void*, int) = nullptr;
    unsigned char (*keycode_)(void*, unsigned long) = nullptr;
    int (*key_)(void*, unsigned int, int, unsigned long) = nullptr;
    int (*button_)(void*, unsigned int, int, unsigned long) = nullptr;
    int (*motion_)(void*, int, int, int, unsigned long) = nullptr;
    int (*query_)(void*, int*, int*, int*, int*) = nullptr;
};

// Ends the window if it is still running when the test ends (a check failed on the way).
class StopOnExit {
  public:
    explicit StopOnExit(fs::path dir) : dir_(std::move(dir)) {}
    ~StopOnExit()
    {
        if (fs::exists(dir_ / "rc") || !fs::exists(dir_ / "pid"))
            return;
        const pid_t pid = pid_t(std::atol(test::read_file(dir_ / "pid").c_str()));
        if (pid > 0)
            kill(pid, SIGTERM); // timeout passes it on to the window
        wait_for([&] { return fs::exists(dir_ / "rc"); }, 10);
    }
    StopOnExit(const StopOnExit&) = delete;
    StopOnExit& operator=(const StopOnExit&) = delete;

  private:
    fs::path dir_;
};

// onlab window started in `dir` in the background (no --frames: Esc ends it), with the source
// tree's glsl/ copied there, so that the test can break and mend a shader while it runs. `exe`:
// build/onlab, or a copy of it in an install tree of the test's own.
// The window's exit code lands in `rc` whole: written to rc.tmp, then renamed, since a test
// that sees `rc` exist reads it at once (a plain `> rc` is empty for a moment).
void start_window(const fs::path& dir, const std::string& exe = ONLAB_EXE)
{
    fs::copy(test::glsl_dir(), dir / "glsl", fs::copy_options::recursive);
    const std::string cmd = "cd '" + dir.string() +
                            "' && (sh -c 'echo $$ > pid; exec timeout 150 \"$0\" window "
                            "--size 800x450 --glsl-dir glsl' '" +
                            exe + "' >out 2>err; echo $? > rc.tmp; mv rc.tmp rc) &";
    REQUIRE(std::system(cmd.c_str()) == 0);
}

// A screenshot's onlab: attribute (the scene it was drawn from).
std::string attribute(const fs::path& png, const std::string& key)
{
    const OIIO::ImageBuf image(png.string());
    return image.spec().get_string_attribute("onlab:" + key);
}

// The share of pixels that differ by more than 0.05 in a channel: 0 for the same scene (the
// renderer's image, read after its draw has finished: the test "a frame read back after the
// present pass"), while the keys tested change a third of the picture or more: U moves the whole
// grid, D lays it out again.
float changed_share(const fs::path& a, const fs::path& b)
{
    OIIO::ImageBuf x(a.string()), y(b.string());
    REQUIRE(x.read());
    REQUIRE(y.read());
    const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(x, y, 0.05f, 0.05f);
    return float(r.nfail) / float(x.spec().image_pixels());
}

// Each S a screenshot in order: shot(n) taps S and waits for onlab-window-N.png.
struct Shots {
    FakeInput& input;
    fs::path dir;
    int taken = 0;

    std::string err() const { return test::read_file(dir / "err"); }
    bool err_has(const std::string& what, size_t times = 1) const
    {
        const std::string e = err();
        size_t n = 0;
        for (size_t at = e.find(what); at != std::string::npos; at = e.find(what, at + 1))
            ++n;
        return n >= times;
    }
    fs::path shot()
    {
        sleep_ms(300); // a frame or two for the key before to take effect
        input.tap(XK_s);
        const std::string name = "onlab-window-" + std::to_string(++taken) + ".png";
        REQUIRE_MESSAGE(wait_for([&] { return err_has("wrote " + name); }, 30), err());
        return dir / name;
    }
};

} // namespace

TEST_SUITE("window input")
{
    TEST_CASE(
        "shortcuts typed on the X keyboard: S and F12, an arrow, L, Esc, and none while ImGui "
        "holds the mouse")
    {
        REQUIRE_MESSAGE(std::getenv("DISPLAY"), "run under xvfb-run (ctest does)");
        FakeInput input;
        REQUIRE_MESSAGE(input.ok(), "needs libX11.so.6 and libXtst.so.6 (Debian libxtst6), and "
                                    "an X server with the XTEST extension (Xvfb has it)");
        const test::TempDir dir("window_keys");
        // No --frames: only Esc ends this run. timeout is the guard if a key never arrives, and
        // StopOnExit ends the run (through timeout's pid) when a failed check ends the test.
        const std::string cmd = "cd '" + dir.path().string() +
                                "' && (sh -c 'echo $$ > pid; exec timeout 120 \"$0\" window "
                                "--size 800x450 --report r.json' '" ONLAB_EXE
                                "' >out 2>err; echo $? > rc.tmp; mv rc.tmp rc) &";
        REQUIRE(std::system(cmd.c_str()) == 0);
        const StopOnExit stop(dir.path());
        const auto err_has = [&](const std::string& what) {
            return test::read_file(dir / "err").find(what) != std::string::npos;
        };
        const auto wrote = [&](int n) {
            const std::string line = "wrote onlab-window-" + std::to_string(n) + ".png";
            return wait_for([&] { return err_has(line); }, 30);
        };
        REQUIRE_MESSAGE(wait_for([&] { return err_has("watching"); }, 60),
                        test::read_file(dir / "err"));

        input.move(600, 300); // over the grid, clear of the panels
        input.tap(XK_s);
        REQUIRE_MESSAGE(wrote(1), test::read_file(dir / "err")); // frames are running

        // Held down on the control panel's title bar, the mouse makes ImGui's active item the
        // window's move: WantCaptureKeyboard, and S is not a shortcut. (At 800x450 the panel
        // starts collapsed to a bar from x = 10 to 120.)
        input.move(60, 18);
        sleep_ms(300);
        input.button(1, true);
        sleep_ms(1000);
        input.tap(XK_s);
        sleep_ms(500);
        input.button(1, false);
        input.move(600, 300);
        sleep_ms(300); // ImGui's capture flags trail its mouse by a frame

        input.tap(XK_F12);
        REQUIRE_MESSAGE(wrote(2), test::read_file(dir / "err"));
        input.key(XK_Down, true); // held: the light goes down half a degree a frame
        sleep_ms(400);
        input.key(XK_Down, false);
        input.tap(XK_s);
        REQUIRE_MESSAGE(wrote(3), test::read_file(dir / "err"));
        input.tap(XK_l); // the LUT switch off: no row reads the texture
        sleep_ms(300);
        input.tap(XK_Escape);
        REQUIRE_MESSAGE(wait_for([&] { return fs::exists(dir / "rc"); }, 30),
                        test::read_file(dir / "err"));
        const std::string err = test::read_file(dir / "err");
        CAPTURE(err);
        CHECK(test::read_file(dir / "rc") == "0\n"); // Esc, not timeout's 124
        // The S under the held mouse wrote nothing: F12's was the second, the last S's the third.
        CHECK(!fs::exists(dir / "onlab-window-4.png"));

        OIIO::ImageBuf before((dir / "onlab-window-2.png").string()),
            after((dir / "onlab-window-3.png").string());
        REQUIRE(before.read());
        REQUIRE(after.read());
        const OIIO::ImageBufAlgo::CompareResults moved =
            OIIO::ImageBufAlgo::compare(before, after, 0.05f, 0.05f);
        CHECK_MESSAGE(moved.maxerror > 0.1, "the arrow did not move the light");

        const nlohmann::json report = nlohmann::json::parse(test::read_file(dir / "r.json"));
        CHECK(report["textures"].empty());
    }
    TEST_CASE("presets 1, 2 and 3, D's difference rows, H and U typed, and a broken shader undoing "
              "the D that needed a new program")
    {
        REQUIRE_MESSAGE(std::getenv("DISPLAY"), "run under xvfb-run (ctest does)");
        FakeInput input;
        REQUIRE(input.ok());
        const test::TempDir dir("window_presets");
        start_window(dir.path());
        const StopOnExit stop(dir.path());
        Shots shots{input, dir.path()};
        REQUIRE_MESSAGE(wait_for([&] { return shots.err_has("watching"); }, 60), shots.err());
        input.move(600, 300); // over the grid, clear of the panels
        const fs::path first = shots.shot();
        input.tap(XK_2);
        const fs::path moon = shots.shot();
        CHECK(attribute(moon, "models") == "on-full");
        CHECK(attribute(moon, "sigmas") == "0,1");
        CHECK(attribute(moon, "light") == "theta=0deg phi=0deg from the view axis");
        input.tap(XK_3);
        CHECK(attribute(shots.shot(), "light") == "theta=80deg phi=180deg from the view axis");
        input.tap(XK_1);
        const fs::path back = shots.shot();
        CHECK(attribute(back, "light") == "theta=45deg phi=135deg from the view axis");
        CHECK(attribute(back, "models") == attribute(first, "models"));
        CHECK(changed_share(first, back) == 0.0f);
        for (unsigned long key : {XK_h, XK_h, XK_v, XK_v, XK_r}) // help, vsync: on and off
            input.tap(key);
        input.tap(XK_u); // the controls hidden: the grid as `render --no-labels` draws it
        CHECK(changed_share(back, shots.shot()) > 0.2f);
        input.tap(XK_u);
        CHECK(changed_share(back, shots.shot()) == 0.0f);

        // A broken shader: the programs drawn so far stay, but D's rows need programs of their
        // own, which do not compile: the window puts the last good scene back and draws on.
        const fs::path brdf = dir / "glsl/brdf/oren_nayar.glsl";
        const std::string good = test::read_file(brdf);
        std::ofstream(brdf, std::ios::app) << "this is not glsl\n";
        REQUIRE_MESSAGE(wait_for([&] { return shots.err_has("glsl/brdf/oren_nayar.glsl:"); }, 30),
                        shots.err());
        input.tap(XK_d);
        CHECK(changed_share(back, shots.shot()) == 0.0f); // no difference rows
        test::write_file(brdf, good);
        REQUIRE_MESSAGE(wait_for([&] { return shots.err_has("shaders reloaded"); }, 30),
                        shots.err());
        input.tap(XK_d); // every row against the reference, then none again
        CHECK(changed_share(back, shots.shot()) > 0.2f);
        input.tap(XK_d);
        CHECK(changed_share(back, shots.shot()) == 0.0f);
        input.tap(XK_Escape);
        REQUIRE_MESSAGE(wait_for([&] { return fs::exists(dir / "rc"); }, 30), shots.err());
        CHECK(test::read_file(dir / "rc") == "0\n");
    }
    TEST_CASE("a preset key whose scene does not load leaves the scene as it was")
    {
        REQUIRE_MESSAGE(std::getenv("DISPLAY"), "run under xvfb-run (ctest does)");
        FakeInput input;
        REQUIRE(input.ok());
        const test::TempDir dir("window_preset_missing");
        // An install tree whose scenes/ holds the default preset alone: onlab finds its presets
        // beside the executable (base/files.h installed_or_source), and moon.json is not there.
        fs::create_directories(dir / "prefix/bin");
        fs::create_directories(dir / "prefix/share/onlab/scenes");
        fs::copy_file(ONLAB_EXE, dir / "prefix/bin/onlab");
        fs::copy_file(test::source_dir() / "scenes/default.json",
                      dir / "prefix/share/onlab/scenes/default.json");
        start_window(dir.path(), (dir / "prefix/bin/onlab").string());
        const StopOnExit stop(dir.path());
        Shots shots{input, dir.path()};
        REQUIRE_MESSAGE(wait_for([&] { return shots.err_has("watching"); }, 60), shots.err());
        input.move(600, 300);
        const fs::path before = shots.shot();
        input.tap(XK_2); // moon.json: no such file, said in the panel
        const fs::path after = shots.shot();
        CHECK(attribute(after, "light") == "theta=45deg phi=135deg from the view axis");
        CHECK(attribute(after, "models") == attribute(before, "models"));
        CHECK(changed_share(before, after) == 0.0f);
        input.tap(XK_3); // grazing.json neither
        CHECK(changed_share(before, shots.shot()) == 0.0f);
        input.tap(XK_Escape);
        REQUIRE_MESSAGE(wait_for([&] { return fs::exists(dir / "rc"); }, 30), shots.err());
        CHECK(test::read_file(dir / "rc") == "0\n");
    }
}
