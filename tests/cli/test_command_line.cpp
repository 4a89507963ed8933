// cli/command_line.h: argv into each subcommand's arguments, with nothing run: the subcommand
// found, every option reaching its field, the defaults --help states, and what is refused first.
#include <doctest/doctest.h>

#include <sstream>

#include "cli_helpers.h"

using namespace onlab;
using test::parse_words;
using test::usage_error;

TEST_SUITE("command_line")
{
    TEST_CASE("each subcommand is found by its name")
    {
        const std::vector<std::pair<const char*, Command>> names = {
            {"render", Command::render}, {"window", Command::window},
            {"eval", Command::eval},     {"compare", Command::compare},
            {"bench", Command::bench},   {"stability", Command::stability},
            {"lut", Command::lut},       {"albedo", Command::albedo},
            {"truth", Command::truth}};
        for (const auto& [name, command] : names) {
            CAPTURE(name);
            CHECK(parse_words({name}).command == command);
        }
    }

    TEST_CASE("render: the defaults --help states, and every option into its field")
    {
        const RenderArgs d = parse_words({"render"}).render;
        CHECK(d.out == "screenshots/render.png");
        CHECK(d.size == "1280x720");
        CHECK(d.reference == "on-full");
        CHECK(d.difference_scale == "0.1");
        CHECK_FALSE(d.labels);
        // Left empty: the scene's own (or the scene file's) value stands.
        for (const std::string* empty :
             {&d.models, &d.sigmas, &d.light, &d.rho, &d.lut_size, &d.glsl_dir, &d.scene, &d.report,
              &d.max_error, &d.error_table, &d.difference})
            CHECK(empty->empty());

        const CommandLine cl = parse_words({"render",      "--out",
                                            "a.exr",       "--size",
                                            "64x32",       "--models",
                                            "lambert,eon", "--sigmas",
                                            "0,0.5",       "--light",
                                            "30,200",      "--rho",
                                            "0.25",        "--lut-size",
                                            "64",          "--glsl-dir",
                                            "g",           "--scene",
                                            "s.json",      "--report",
                                            "r.json",      "--max-error",
                                            "0.05",        "--error-table",
                                            "t.json",      "--difference",
                                            "1",           "--reference",
                                            "lambert",     "--difference-scale",
                                            "0.5",         "--labels",
                                            "--platform",  "egl"});
        const RenderArgs& r = cl.render;
        CHECK(r.out == "a.exr");
        CHECK(r.size == "64x32");
        CHECK(r.models == "lambert,eon");
        CHECK(r.sigmas == "0,0.5");
        CHECK(r.light == "30,200");
        CHECK(r.rho == "0.25");
        CHECK(r.lut_size == "64");
        CHECK(r.glsl_dir == "g");
        CHECK(r.scene == "s.json");
        CHECK(r.report == "r.json");
        CHECK(r.max_error == "0.05");
        CHECK(r.error_table == "t.json");
        CHECK(r.difference == "1");
        CHECK(r.reference == "lambert");
        CHECK(r.difference_scale == "0.5");
        CHECK(r.labels);
        CHECK(cl.platform == "egl");
    }

    TEST_CASE("window: the grid options and its own, but no --platform (a window is not headless)")
    {
        const WindowCliArgs d = parse_words({"window"}).window;
        CHECK(d.frames == "0");
        CHECK(d.grid.size == "1280x720");
        CHECK(d.screenshot.empty());
        CHECK(d.resize.empty());
        CHECK(d.exit_after_reload.empty());
        CHECK_FALSE(d.no_ui);

        const WindowCliArgs w =
            parse_words({"window", "--size", "320x200", "--models", "eon", "--frames", "3",
                         "--screenshot", "w.png", "--no-ui", "--resize", "64x48",
                         "--exit-after-reload", "2", "--difference", "0"})
                .window;
        CHECK(w.grid.size == "320x200");
        CHECK(w.grid.models == "eon");
        CHECK(w.grid.difference == "0");
        CHECK(w.frames == "3");
        CHECK(w.screenshot == "w.png");
        CHECK(w.no_ui);
        CHECK(w.resize == "64x48");
        CHECK(w.exit_after_reload == "2");
        CHECK(usage_error([] {
                  parse_words({"window", "--platform", "egl"});
              }).find("--platform") != std::string::npos);
        CHECK_THROWS_AS(parse_words({"render", "--frames", "3"}), UsageError); // window's own
    }

    TEST_CASE("eval and compare: defaults and options")
    {
        const EvalArgs e0 = parse_words({"eval"}).eval;
        CHECK(e0.backend == "cpu");
        CHECK(e0.lut_size == "512");
        CHECK(e0.models.empty()); // every model
        const CommandLine e =
            parse_words({"eval", "--backend", "gl", "--models", "on-full", "--lut-size", "64",
                         "--glsl-dir", "g", "--platform", "osmesa"});
        CHECK(e.eval.backend == "gl");
        CHECK(e.eval.models == "on-full");
        CHECK(e.eval.lut_size == "64");
        CHECK(e.eval.glsl_dir == "g");
        CHECK(e.platform == "osmesa");

        const CompareArgs c0 = parse_words({"compare"}).compare;
        CHECK(c0.reference == "on-full");
        CHECK(c0.backend == "cpu");
        CHECK(c0.models.empty());
        const CommandLine c =
            parse_words({"compare", "--models", "eon", "--reference", "lambert", "--backend", "gl",
                         "--glsl-dir", "g", "--platform", "egl"});
        CHECK(c.compare.models == "eon");
        CHECK(c.compare.reference == "lambert");
        CHECK(c.compare.backend == "gl");
        CHECK(c.compare.glsl_dir == "g");
        CHECK(c.platform == "egl");
    }

    TEST_CASE("bench, stability and lut: defaults and options")
    {
        const BenchArgs b0 = parse_words({"bench"}).bench;
        CHECK(b0.size == "1280x720");
        CHECK(b0.frames == "30");
        CHECK(b0.dispatch == "both");
        CHECK(b0.samples == "4");
        CHECK_FALSE(b0.scaling);
        CHECK_FALSE(b0.lut_study);
        const CommandLine b = parse_words(
            {"bench",       "--size",        "64x64",   "--frames",   "2",      "--models",
             "eon",         "--dispatch",    "uniform", "--samples",  "1",      "--scaling",
             "--lut-study", "--error-table", "t.json",  "--json",     "b.json", "--markdown",
             "b.md",        "--glsl-dir",    "g",       "--platform", "egl"});
        CHECK(b.bench.size == "64x64");
        CHECK(b.bench.frames == "2");
        CHECK(b.bench.models == "eon");
        CHECK(b.bench.dispatch == "uniform");
        CHECK(b.bench.samples == "1");
        CHECK(b.bench.scaling);
        CHECK(b.bench.lut_study);
        CHECK(b.bench.error_table == "t.json");
        CHECK(b.bench.json == "b.json");
        CHECK(b.bench.markdown == "b.md");
        CHECK(b.bench.glsl_dir == "g");
        CHECK(b.platform == "egl");

        const CommandLine s =
            parse_words({"stability", "--models", "eon", "--json", "s.json", "--markdown", "s.md",
                         "--glsl-dir", "g", "--platform", "egl"});
        CHECK(s.stability.models == "eon");
        CHECK(s.stability.json == "s.json");
        CHECK(s.stability.markdown == "s.md");
        CHECK(s.stability.glsl_dir == "g");
        CHECK(s.platform == "egl");

        const LutArgs l0 = parse_words({"lut"}).lut;
        CHECK(l0.out == "lut.exr");
        CHECK(l0.size == "512");
        CHECK_FALSE(l0.chapter);
        const LutArgs l = parse_words({"lut", "--out", "t.exr", "--size", "64", "--chapter"}).lut;
        CHECK(l.out == "t.exr");
        CHECK(l.size == "64");
        CHECK(l.chapter);
        CHECK_THROWS_AS(parse_words({"lut", "--platform", "egl"}), UsageError); // no GL
    }

    TEST_CASE("albedo and truth: defaults and options")
    {
        const AlbedoArgs a0 = parse_words({"albedo"}).albedo;
        CHECK(a0.sigmas.empty()); // so that --roughness alone is told from both given
        CHECK(albedo_job(a0).sigmas == std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1});
        CHECK(a0.rho == "1");
        CHECK(a0.models.empty()); // every model but the +lut ones
        CHECK(a0.angles.empty()); // 0 to 85 deg by 5, and 89 deg
        const AlbedoArgs a = parse_words({"albedo", "--models", "eon", "--sigmas", "0.3", "--rho",
                                          "0.5", "--angles", "0,1", "--markdown", "a.md"})
                                 .albedo;
        CHECK(a.models == "eon");
        CHECK(a.sigmas == "0.3");
        CHECK(a.rho == "0.5");
        CHECK(a.angles == "0,1");
        CHECK(a.markdown == "a.md");

        const TruthArgs t0 = parse_words({"truth"}).truth;
        CHECK(t0.samples == "1000000");
        CHECK(t0.seed == "1");
        CHECK(t0.threads.empty()); // every CPU
        CHECK(t0.density == "solid-angle");
        CHECK_FALSE(t0.two_bounce);
        const TruthArgs t = parse_words({"truth", "--samples", "100", "--seed", "7", "--threads",
                                         "2", "--slope-density", "angle", "--two-bounce"})
                                .truth;
        CHECK(t.samples == "100");
        CHECK(t.seed == "7");
        CHECK(t.threads == "2");
        CHECK(t.density == "angle");
        CHECK(t.two_bounce);
    }

    TEST_CASE("a later option overrides an earlier one (scripts append overrides)")
    {
        CHECK(parse_words({"render", "--size", "1x1", "--size", "2x2"}).render.size == "2x2");
        CHECK(parse_words({"truth", "--seed", "3", "--seed", "4"}).truth.seed == "4");
    }

    TEST_CASE("an option given an empty value is refused, naming it")
    {
        CHECK(usage_error([] {
                  parse_words({"render", "--sigmas", ""});
              }) == "--sigmas '': an empty value");
        CHECK(usage_error([] {
                  parse_words({"eval", "--models", ""});
              }) == "--models '': an empty value");
        CHECK(usage_error([] {
                  parse_words({"truth", "--threads", ""});
              }) == "--threads '': an empty value");
    }

    TEST_CASE("CLI11's refusals become UsageErrors that name the option or word")
    {
        CHECK(usage_error([] {
                  parse_words({"render", "--size"});
              }).find("--size") != std::string::npos);
        CHECK(usage_error([] {
                  parse_words({"render", "--nosuch"});
              }).find("--nosuch") != std::string::npos);
        CHECK(usage_error([] {
                  parse_words({"render", "extra"});
              }).find("extra") != std::string::npos);
    }

    TEST_CASE("a bare onlab lists the subcommands, and an option before one is named")
    {
        CHECK(usage_error([] { parse_words({}); }) ==
              "a subcommand is required, one of: render, window, eval, compare, bench, "
              "stability, lut, albedo, truth, plot, check (onlab --help says what each does)");
        CHECK(test::starts_with(usage_error([] {
                                    parse_words({"--sigmas", "1"});
                                }),
                                "unknown option '--sigmas' before the subcommand"));
        CHECK(usage_error([] {
                  parse_words({"--version", "extra"});
              }) == "--version takes nothing after it (got 'extra')");
    }

    TEST_CASE("an unknown option is named with the one most likely meant")
    {
        CHECK(usage_error([] {
                  parse_words({"render", "--sigma", "0.5"});
              }) == "unknown option '--sigma' of render (did you mean '--sigmas'?) (onlab render "
                    "--help lists them)");
        CHECK(usage_error([] {
                  parse_words({"render", "--sigma=0.5"});
              }).find("'--sigma' of render (did you mean '--sigmas'?)") != std::string::npos);
        // The first unknown word after good options, values that look like options skipped.
        CHECK(test::starts_with(usage_error([] {
                                    parse_words({"render", "--sigmas", "-1", "--labels", "--light",
                                                 "45,0", "--sizes", "64x64"});
                                }),
                                "unknown option '--sizes' of render (did you mean '--size'?)"));
        CHECK(usage_error([] {
                  parse_words({"bench", "--frame", "2"});
              }).find("(did you mean '--frames'?)") != std::string::npos);
        CHECK(usage_error([] {
                  parse_words({"truth", "--seeds", "2"});
              }).find("(did you mean '--seed'?)") != std::string::npos);
        // Nothing close: no guess.
        CHECK(usage_error([] {
                  parse_words({"render", "--colour", "red"});
              }) == "unknown option '--colour' of render (onlab render --help lists them)");
        CHECK(usage_error([] {
                  parse_words({"render", "extra"});
              }) ==
              "unexpected argument 'extra' of render (each value follows its option: --option "
              "VALUE)");
    }

    TEST_CASE("an unknown subcommand is named, with the known ones, its control characters escaped")
    {
        CHECK(usage_error([] { parse_words({"rendr"}); }) ==
              "unknown subcommand 'rendr' (did you mean 'render'?) (known: render, window, eval, "
              "compare, bench, stability, lut, albedo, truth, plot, check)");
        CHECK(usage_error([] { parse_words({"graph"}); }).find("did you mean") ==
              std::string::npos);
        CHECK(test::starts_with(usage_error([] { parse_words({"a\x1b[31mb"}); }),
                                "unknown subcommand 'a\\u001b[31mb'"));
    }

    TEST_CASE("--version alone asks for the version, and with anything else it is no subcommand")
    {
        CHECK(parse_words({"--version"}).command == Command::version);
        CHECK_THROWS_AS(parse_words({"--version", "extra"}), UsageError);
    }

    TEST_CASE("--help is printed to the stream given, exit code 0, and nothing is run")
    {
        std::ostringstream help;
        const CommandLine cl = parse_words({"render", "--size", "64x64", "--help"}, help);
        CHECK(cl.command == Command::help);
        CHECK(cl.help_exit == 0);
        CHECK(help.str().find("render the sphere grid headless") != std::string::npos);
        CHECK(help.str().find("--labels") != std::string::npos);
        CHECK(help.str().find("--platform") != std::string::npos);

        std::ostringstream top;
        CHECK(parse_words({"--help"}, top).command == Command::help);
        for (const char* name : {"render", "window", "eval", "compare", "bench", "stability", "lut",
                                 "albedo", "truth", "--version"}) {
            CAPTURE(name);
            CHECK(top.str().find(name) != std::string::npos);
        }

        std::ostringstream window;
        parse_words({"window", "--help"}, window);
        CHECK(window.str().find("Keyboard and mouse:") != std::string::npos);
    }

    TEST_CASE("--help names each value's kind, never TEXT, and puts the default after the text")
    {
        for (const char* name : {"render", "window", "eval", "compare", "bench", "stability", "lut",
                                 "albedo", "truth", "plot"}) {
            CAPTURE(name);
            std::ostringstream help;
            parse_words({name, "--help"}, help);
            CHECK(help.str().find("TEXT") == std::string::npos);
            // Every option that takes a value shows a kind after its name; a flag shows none.
            std::istringstream lines(help.str());
            for (std::string line; std::getline(lines, line);) {
                if (line.rfind("  --", 0) != 0)
                    continue;
                CAPTURE(line);
                const std::string opt = line.substr(2, line.find(' ', 2) - 2);
                const bool flag = opt == "--labels" || opt == "--no-labels" || opt == "--no-ui" ||
                                  opt == "--scaling" || opt == "--lut-study" ||
                                  opt == "--timing-only" || opt == "--chapter" ||
                                  opt == "--two-bounce" || opt == "--move-light" ||
                                  opt == "--resources";
                // "--size WxH   ...": a kind right after the name; a flag's name is padded.
                const bool kind = line.size() > opt.size() + 3 && line[opt.size() + 3] != ' ';
                CHECK(kind != flag);
            }
        }
        std::ostringstream render;
        parse_words({"render", "--help"}, render);
        CHECK(render.str().find("--size WxH ") != std::string::npos);
        CHECK(render.str().find("--rho NUMBER ") != std::string::npos);
        CHECK(render.str().find("--models LIST ") != std::string::npos);
        CHECK(render.str().find("(default: 1280x720)") != std::string::npos);
        CHECK(render.str().find("OSMesa or EGL") != std::string::npos);
        CHECK(render.str().find("--platform osmesa|egl ") != std::string::npos);
        std::ostringstream eval;
        parse_words({"eval", "--help"}, eval);
        CHECK(eval.str().find("theta_i, theta_r within [0, pi]") != std::string::npos);
        CHECK(eval.str().find("phi within [-2 pi, 2 pi]") != std::string::npos);
        std::ostringstream window;
        parse_words({"window", "--help"}, window);
        CHECK(window.str().find("--screenshot PATH") != std::string::npos);
        CHECK(window.str().find(".png (8-bit sRGB") != std::string::npos);
    }
}
