// cli/render_window.h: the grid options checked into a scene, render's job and window's
// arguments; each bad value refused naming its option, before anything is drawn.
#include <doctest/doctest.h>

#include <filesystem>

#include "cli_helpers.h"
#include "support.h"

using namespace onlab;
using test::parse_words;
using test::starts_with;
using test::usage_error;

namespace {

RenderArgs render_args(const std::vector<std::string>& options)
{
    std::vector<std::string> words{"render"};
    words.insert(words.end(), options.begin(), options.end());
    return parse_words(words).render;
}

WindowCliArgs window_args(const std::vector<std::string>& options)
{
    std::vector<std::string> words{"window"};
    words.insert(words.end(), options.begin(), options.end());
    return parse_words(words).window;
}

} // namespace

TEST_SUITE("render_window")
{
    TEST_CASE("no grid options: the scene --help and the README describe")
    {
        const GridScene s = scene_from(render_args({}));
        CHECK(s.rows == parse_model_list("lambert,on-full,on-simple,on-simple+lut"));
        CHECK(s.sigmas == std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1});
        CHECK(s.light_theta_deg == 45);
        CHECK(s.light_phi_deg == 135);
        CHECK(s.rho == glm::dvec3(0.8));
        CHECK(s.lut_size == 512);
        CHECK(s.difference_rows.empty());
        CHECK(s.difference_reference == parse_model("on-full"));
        CHECK(s.difference_scale == 0.1);
        CHECK(s.labels); // render labels its images unless --no-labels
        CHECK_FALSE(scene_from(render_args({"--no-labels"})).labels);
        CHECK(s.roughness_unit == RoughnessUnit::sigma_rad);
        CHECK(s.rows_origin == "the default rows");
    }

    TEST_CASE("each grid option reaches the scene")
    {
        const GridScene s = scene_from(
            render_args({"--models", "lambert,eon", "--sigmas", "0,0.5", "--light", "30,200",
                         "--rho", "0.25", "--lut-size", "64", "--labels", "--difference", "1",
                         "--reference", "lambert", "--difference-scale", "0.5"}));
        CHECK(s.rows == std::vector<Model>{parse_model("lambert"), parse_model("eon")});
        CHECK(s.rows_origin == "--models");
        CHECK(s.sigmas == std::vector<double>{0, 0.5});
        CHECK(s.light_theta_deg == 30);
        CHECK(s.light_phi_deg == 200);
        CHECK(s.rho == glm::dvec3(0.25));
        CHECK(s.lut_size == 64);
        CHECK(s.labels);
        CHECK(s.difference_rows == std::vector<int>{1});
        CHECK(s.difference_reference == parse_model("lambert"));
        CHECK(s.difference_scale == 0.5);
    }

    TEST_CASE("a bad grid value is refused naming its option and the value")
    {
        const std::vector<std::pair<std::string, std::string>> cases = {
            {"--sigmas", "abc"},
            {"--sigmas", "0,-1"},
            {"--light", "a,b"},
            {"--rho", "abc"},
            {"--rho", "2"},
            {"--lut-size", "abc"},
            {"--lut-size", "1"},
            {"--difference", "abc"},
            {"--difference", "4"},
            {"--difference-scale", "abc"},
            {"--difference-scale", "0"},
            {"--max-error", "abc"},
            {"--max-error", "-1"},
            {"--models", "oren"},
            {"--models", "lambert,,eon"}};
        for (const auto& [option, value] : cases) {
            CAPTURE(option);
            CAPTURE(value);
            const RenderArgs a = render_args({option, value});
            CHECK(starts_with(usage_error([&] { scene_from(a); }), option + " '" + value + "': "));
        }
        CHECK(usage_error([] {
                  scene_from(render_args({"--reference", "nope"}));
              }).find("unknown model 'nope'") != std::string::npos);
    }

    TEST_CASE("a scene file sets the grid: --models, --sigmas, --light and --rho with it refused")
    {
        const std::string scene = (test::source_dir() / "scenes" / "lambert.json").string();
        for (const std::string option : {"--models", "--sigmas", "--light", "--rho"}) {
            CAPTURE(option);
            const RenderArgs a = render_args({"--scene", scene, option, "1"});
            CHECK(usage_error([&] { scene_from(a); }) ==
                  option + " with --scene: the scene file sets it");
        }
    }

    TEST_CASE("render's job: the size and the output checked, nothing written")
    {
        const test::TempDir dir("cli_render_job");
        const std::string out = (dir / "x.exr").string();
        const RenderJob job = render_job(render_args({"--size", "64x32", "--out", out}));
        CHECK(job.size.width == 64);
        CHECK(job.size.height == 32);
        CHECK(job.out == out);
        CHECK(std::filesystem::is_empty(dir.path()));

        CHECK(starts_with(usage_error([&] {
                              render_job(render_args({"--size", "abc", "--out", out}));
                          }),
                          "--size 'abc': "));
        const std::string tiff = (dir / "x.tiff").string();
        CHECK(usage_error([&] {
                  render_job(render_args({"--out", tiff}));
              }) == "--out '" + tiff + "': the extension must be .png or .exr");
        CHECK(starts_with(usage_error([&] {
                              render_job(render_args({"--out", "/nonexistent/dir/x.png"}));
                          }),
                          "cannot write '/nonexistent/dir/x.png'"));
    }

    TEST_CASE("window's arguments: each option reaches its field")
    {
        const WindowArgs d = window_args_from(window_args({}));
        CHECK(d.width == 1280);
        CHECK(d.height == 720);
        CHECK(d.frames == 0); // until closed
        CHECK(d.exit_after_reload == -1);
        CHECK_FALSE(d.no_ui);

        const WindowArgs w = window_args_from(
            window_args({"--size", "320x200", "--frames", "3", "--no-ui", "--resize", "64x48",
                         "--exit-after-reload", "0", "--glsl-dir", "g", "--sigmas", "0.3"}));
        CHECK(w.width == 320);
        CHECK(w.height == 200);
        CHECK(w.frames == 3);
        CHECK(w.no_ui);
        CHECK(w.resize_width == 64);
        CHECK(w.resize_height == 48);
        CHECK(w.exit_after_reload == 0);
        CHECK(w.glsl_dir == "g");
        CHECK(w.scene.sigmas == std::vector<double>{0.3});
    }

    TEST_CASE("window: a bad value is refused naming its option")
    {
        const std::vector<std::pair<std::string, std::string>> cases = {
            {"--frames", "abc"}, {"--frames", "-1"},           {"--resize", "abc"},
            {"--resize", "0x0"}, {"--exit-after-reload", "x"}, {"--size", "3x"},
            {"--rho", "abc"}};
        for (const auto& [option, value] : cases) {
            CAPTURE(option);
            const WindowCliArgs a = window_args({option, value});
            CHECK(starts_with(usage_error([&] { window_args_from(a); }),
                              option + " '" + value + "': "));
        }
        CHECK(usage_error([] {
                  window_args_from(window_args({"--screenshot", "w.png"}));
              }) == "--screenshot needs --frames N (the frame to capture)");
    }

    TEST_CASE("window --idle-seconds: above 0 and at most 3600 seconds, and never with --frames")
    {
        CHECK(window_args_from(window_args({"--idle-seconds", "0.5"})).idle_seconds == 0.5);
        CHECK(window_args_from(window_args({"--idle-seconds", "3600"})).idle_seconds == 3600);
        for (const char* value : {"abc", "0", "-1", "inf", "nan", "3600.5", "1e9", "0x10"}) {
            CAPTURE(value);
            CHECK(usage_error([&] {
                      window_args_from(window_args({"--idle-seconds", value}));
                  }) == std::string("--idle-seconds '") + value +
                            "': expected seconds, more than 0 and at most 3600");
        }
        // The one waits for input and draws nothing, the other draws N frames and exits.
        CHECK(usage_error([] {
                  window_args_from(window_args({"--idle-seconds", "2", "--frames", "3"}));
              }) == "--idle-seconds and --frames: the one rests, the other draws");
    }

    TEST_CASE("window --screenshot: .png in any case, and nothing else (the help says PNG)")
    {
        for (const char* name : {"w.png", "w.PNG", "dir/w.Png"}) {
            CAPTURE(name);
            CHECK(
                window_args_from(window_args({"--screenshot", name, "--frames", "2"})).screenshot ==
                name);
        }
        // The framebuffer is 8-bit sRGB as shown: an .exr would hold encoded values as linear.
        for (const char* name : {"w.exr", "w.EXR", "w.jpg", "w.tiff", "w"}) {
            CAPTURE(name);
            CHECK(usage_error([&] {
                      window_args_from(window_args({"--screenshot", name, "--frames", "2"}));
                  }) == std::string("--screenshot '") + name +
                            "': the window's framebuffer is written as .png (8-bit sRGB, as "
                            "shown); `onlab render --out x.exr` writes linear float");
        }
    }

    TEST_CASE("--max-error with --models: a note that the budget chooses, none otherwise")
    {
        CHECK(max_error_note(render_args({"--max-error", "0.05", "--models", "lambert,eon"})) ==
              "--max-error chooses every sphere's model (the cheapest within the budget, of the "
              "models the error table measured); --models 'lambert,eon' sets only the number of "
              "rows");
        CHECK(max_error_note(render_args({"--max-error", "0.05"})).empty());
        CHECK(max_error_note(render_args({"--models", "lambert"})).empty());
        CHECK(max_error_note(window_args({"--max-error", "0", "--models", "eon"}).grid) != "");
        // The rows keep --models' count; every cell's model is the budget's.
        const GridScene s = scene_from(
            render_args({"--max-error", "0", "--models", "lambert,eon", "--sigmas", "0.3,0.6"}));
        CHECK(s.rows.size() == 2);
        CHECK(s.cell_models.size() == 4);
        for (const auto& [cell, choice] : s.cell_models)
            CHECK(choice.model == parse_model("on-full")); // E = 0: the reference itself
    }
}
