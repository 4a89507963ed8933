// The CLI11 tree: every subcommand's options, their help texts and defaults; argv parsed through
// it, with the checks and messages of command_line_messages.h around CLI11's.
#include "cli/command_line.h"

#include <memory>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "base/errors.h"
#include "base/parse.h"
#include "brdf/models.h"
#include "cli/command_line_messages.h"
#include "cli/command_line_parts.h"
#include "cli/limit_options.h"
#include "cli/user_options.h"
#include "ui/demo.h"

namespace onlab {

using namespace detail;

namespace {

const char* const kGlslDirHelp = "shader directory (default: the source tree's glsl/ for a build, "
                                 "share/onlab/glsl installed; onlab --version names it)";

void add_platform(CLI::App* sub, std::string& platform)
{
    sub->add_option("--platform", platform,
                    "headless GL: osmesa (default, or $ONLAB_PLATFORM) or egl (surfaceless)")
        ->type_name("osmesa|egl");
}

// The grid options shared by render and window.
void add_grid_options(CLI::App* sub, RenderArgs& r)
{
    sub->add_option("--size", r.size, "frame size in pixels")
        ->type_name(kSize)
        ->capture_default_str();
    sub->add_option("--models", r.models, "rows, " + model_help())
        ->type_name(kList)
        ->default_str("lambert,on-full,on-simple,on-simple+lut");
    sub->add_option("--sigmas", r.sigmas, "columns: roughness sigma in radians, 0 to 1e6")
        ->type_name(kList)
        ->default_str("0,0.2,0.4,0.6,0.8,1");
    sub->add_option("--roughness", r.roughness,
                    "columns as roughness r in [0, 0.9) (OpenPBR, MaterialX, Blender), mapped to "
                    "sigma as docs/roughness.md says; instead of --sigmas")
        ->type_name(kList);
    sub->add_option("--light", r.light,
                    "THETA_DEG,PHI_DEG: light direction from the view axis, and about it "
                    "counter-clockwise from screen right")
        ->type_name("DEG,DEG")
        ->default_str("45,135");
    sub->add_option("--rho", r.rho, "albedo in [0, 1]")->type_name(kNumber)->default_str("0.8");
    sub->add_option("--lut-size", r.lut_size, "texels a side of onlab's sin*tan table")
        ->type_name(kCount)
        ->default_str("512, or the scene's");
    sub->add_option("--glsl-dir", r.glsl_dir, kGlslDirHelp)->type_name("DIR");
    sub->add_option("--scene", r.scene,
                    "a scene file (JSON; scenes/README.md) instead of the grid options; a bare "
                    "name missing here is read from onlab's scenes (onlab --version names them)")
        ->type_name(kPath);
    sub->add_option("--allow-models", r.allow_models,
                    "with --scene: a folder the scene's file:PATH models may also lie in "
                    "(repeatable; default: the scene file's folder only)")
        ->type_name("DIR")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    sub->add_option("--report", r.report,
                    "write what was created (programs, textures, vertices, materials) as JSON")
        ->type_name(kPath);
    sub->add_option("--max-error", r.max_error,
                    "error budget in pi Lr/(rho E0): each material gets the cheapest model, of "
                    "those the table measured, whose error against on-full stays within it "
                    "(--models then sets only the number of rows)")
        ->type_name(kNumber);
    sub->add_option("--error-table", r.error_table,
                    "the measured table for --max-error (default: docs/data/error-budget.json, "
                    "share/onlab/data installed)")
        ->type_name(kPath);
    sub->add_option("--difference", r.difference,
                    "rows (0-based, comma-separated) shown as |model - reference| heat maps")
        ->type_name(kList);
    sub->add_option("--reference", r.reference, "the difference view's reference model")
        ->type_name(kModel)
        ->capture_default_str();
    sub->add_option("--difference-scale", r.difference_scale,
                    "the heat map's top, in pi Lr/(rho E0)")
        ->type_name(kNumber)
        ->capture_default_str();
    add_user_options(sub, r.params, r.limits, nullptr); // render adds --timeout: window has none
}

CLI::App* add_render(CLI::App& app, CommandLine& cl)
{
    RenderArgs& r = cl.render;
    CLI::App* render =
        app.add_subcommand("render", "render the sphere grid headless (OSMesa or EGL: --platform)");
    render->add_option("--out", r.out, "output image: .png (8-bit sRGB) or .exr (linear float)")
        ->type_name(kPath)
        ->capture_default_str();
    add_grid_options(render, r);
    CLI::Option* labels = render->add_flag(
        "--labels", r.labels,
        "the default: roughness above each column, the model beside each row, the light below");
    render->add_flag("--no-labels", r.no_labels, "the bare grid, without labels")->excludes(labels);
    render
        ->add_option("--sweep", r.sweep,
                     "PARAM=FROM:TO:N, PARAM light-theta, light-phi (degrees), sigma (rad) or r: "
                     "N frames into --out, an animated .gif or a numbered sequence (a %d in a "
                     ".png or .exr name)")
        ->type_name("PARAM=FROM:TO:N");
    add_timeout_option(render, r.timeout);
    add_platform(render, cl.platform);
    return render;
}

CLI::App* add_window(CLI::App& app, WindowCliArgs& w)
{
    CLI::App* window = app.add_subcommand(
        "window", "the live demo: the same grid in a GLFW window with controls (needs a display)");
    add_grid_options(window, w.grid);
    window->add_option("--frames", w.frames, "draw N frames, then exit (0: until closed)")
        ->type_name(kCount)
        ->capture_default_str();
    window
        ->add_option("--screenshot", w.screenshot,
                     "with --frames: write the window's framebuffer after the last frame, as "
                     ".png (8-bit sRGB, as shown; for linear float use render --out x.exr)")
        ->type_name(kPath);
    window->add_flag("--no-ui", w.no_ui,
                     "draw the grid only, no controls or labels (what render --no-labels draws)");
    window->add_option("--resize", w.resize, "with --frames: resize to WxH half way (tests)")
        ->type_name(kSize);
    window
        ->add_option("--exit-after-reload", w.exit_after_reload,
                     "exit N frames after the first shader reload (tests)")
        ->type_name(kCount);
    window->add_flag("--move-light", w.move_light,
                     "turn the light a degree every frame (a redraw each frame); print the median "
                     "and p95 frame times at exit");
    window
        ->add_option("--idle-seconds", w.idle_seconds,
                     "once settled, rest this many seconds, print the CPU the process used "
                     "meanwhile (getrusage), and exit")
        ->type_name("S");
    window->add_flag("--resources", w.resources,
                     "print the live GL objects and the resident memory at the first frame, "
                     "after each 20 shader reloads, and at the last (the soak's figures)");
    window->footer(std::string("Keyboard and mouse:\n") + window_shortcuts());
    return window;
}

CLI::App* add_eval(CLI::App& app, CommandLine& cl)
{
    EvalArgs& e = cl.eval;
    CLI::App* eval = app.add_subcommand(
        "eval", "evaluate models on CSV from stdin (theta_i,theta_r,phi,sigma,rho in radians)");
    eval->add_option("--backend", e.backend, "cpu (double reference) or gl (the GLSL, headless)")
        ->type_name("cpu|gl")
        ->capture_default_str();
    eval->add_option("--models", e.models, model_help() + " (default: all)")->type_name(kList);
    eval->add_option("--lut-size", e.lut_size, "texels a side of onlab's sin*tan table")
        ->type_name(kCount)
        ->capture_default_str();
    eval->add_option("--glsl-dir", e.glsl_dir, kGlslDirHelp)->type_name("DIR");
    add_user_options(eval, e.params, e.limits, &e.timeout);
    eval->footer("Input: the header theta_i,theta_r,phi,sigma,rho, then one row a line, in "
                 "radians:\n  theta_i, theta_r within [0, pi] (light below the horizon gives 0)\n"
                 "  phi within [-2 pi, 2 pi]\n  sigma within [0, 1e6]\n  rho within [0, 1]\n"
                 "A value outside is refused, naming its line and column (an angle that looks "
                 "like degrees, with its value in radians).");
    add_platform(eval, cl.platform);
    return eval;
}

CLI::App* add_compare(CLI::App& app, CommandLine& cl)
{
    CompareArgs& c = cl.compare;
    CLI::App* compare = app.add_subcommand(
        "compare", "tabulate each model's error against a reference over a dense angle grid");
    compare->add_option("--models", c.models, model_help() + " (default: all)")->type_name(kList);
    compare->add_option("--reference", c.reference, "the model compared against, in double")
        ->type_name(kModel)
        ->capture_default_str();
    compare->add_option("--backend", c.backend, "cpu (C++ double) or gl (the GLSL, headless)")
        ->type_name("cpu|gl")
        ->capture_default_str();
    compare->add_option("--glsl-dir", c.glsl_dir, kGlslDirHelp)->type_name("DIR");
    add_user_options(compare, c.params, c.limits, &c.timeout);
    add_platform(compare, cl.platform);
    return compare;
}

CLI::App* add_bench(CLI::App& app, CommandLine& cl)
{
    BenchArgs& b = cl.bench;
    CLI::App* bench = app.add_subcommand(
        "bench", "time and measure the error of every model, side by side, in one run");
    bench->add_option("--size", b.size, "the benchmark frame's size in pixels")
        ->type_name(kSize)
        ->capture_default_str();
    bench
        ->add_option("--grid", b.grid,
                     "each model's frame: ROWSxCOLUMNS spheres (1 to 128 each), the same screen "
                     "covered")
        ->type_name("RxC")
        ->capture_default_str();
    bench->add_option("--frames", b.frames, "timed frames per model, after a warm-up")
        ->type_name(kCount)
        ->capture_default_str();
    bench
        ->add_option("--models", b.models,
                     model_help() + " (default: all; lambert and unlit always)")
        ->type_name(kList);
    bench
        ->add_option("--dispatch", b.dispatch,
                     "per-model (one program per model), uniform (the chapter's one program), or "
                     "both")
        ->type_name("per-model|uniform|both")
        ->capture_default_str();
    bench
        ->add_option("--geometry", b.geometry,
                     "impostor (instanced ray-cast points, the renderer's), mesh (the tessellated "
                     "spheres under MSAA: the earlier renderer), or both, timed side by side")
        ->type_name("impostor|mesh|both")
        ->capture_default_str();
    bench
        ->add_option("--format", b.format,
                     "the impostors' colour target: rgba16f (what PNG and the window use) or "
                     "rgba32f (what EXR uses)")
        ->type_name("rgba16f|rgba32f")
        ->capture_default_str();
    bench->add_option("--samples", b.samples, "MSAA samples of the mesh geometry's framebuffer")
        ->type_name(kCount)
        ->capture_default_str();
    bench->add_flag("--timing-only", b.timing_only,
                    "only the timed frames: no accuracy, frame, quality or SPIR-V pass (what "
                    "scripts/instructions runs under callgrind)");
    bench->add_flag("--scaling", b.scaling,
                    "instead: frame time against resolution and sphere count (lambert, on-simple, "
                    "on-full)");
    bench->add_flag("--lut-study", b.lut_study,
                    "instead: on-simple+lut with tables of every size, format, domain, centring "
                    "and filter: error, memory, time");
    bench
        ->add_option("--error-table", b.error_table,
                     "instead: measure the table that --max-error reads, and write it here")
        ->type_name(kPath);
    bench->add_option("--json", b.json, "write every figure as JSON")->type_name(kPath);
    bench->add_option("--markdown", b.markdown, "write the table as Markdown")->type_name(kPath);
    bench->add_option("--glsl-dir", b.glsl_dir, kGlslDirHelp)->type_name("DIR");
    add_user_options(bench, b.params, b.limits, &b.timeout);
    add_platform(bench, cl.platform);
    return bench;
}

CLI::App* add_stability(CLI::App& app, CommandLine& cl)
{
    StabilityArgs& s = cl.stability;
    CLI::App* stability = app.add_subcommand(
        "stability", "report each model's error, NaN and negative counts in the extreme regions");
    stability->add_option("--models", s.models, model_help() + " (default: all)")->type_name(kList);
    stability->add_option("--json", s.json, "write every figure as JSON")->type_name(kPath);
    stability->add_option("--markdown", s.markdown, "write the report as Markdown")
        ->type_name(kPath);
    stability->add_option("--glsl-dir", s.glsl_dir, kGlslDirHelp)->type_name("DIR");
    add_user_options(stability, s.params, s.limits, &s.timeout);
    add_platform(stability, cl.platform);
    return stability;
}

CLI::App* add_lut(CLI::App& app, LutArgs& l)
{
    CLI::App* lut = app.add_subcommand("lut", "write a sin*tan lookup table as EXR");
    lut->add_option("--out", l.out, "output .exr")->type_name(kPath)->capture_default_str();
    lut->add_option("--size", l.size, "texels a side")->type_name(kCount)->capture_default_str();
    lut->add_flag("--chapter", l.chapter, "the chapter's table instead of onlab's");
    lut->add_option("--preview", l.preview,
                    "also a 740x640 .png to look at: the table tone-mapped (s = sign(v) "
                    "log10(1 + |v|), heat map), with its axes and a colour bar")
        ->type_name(kPath);
    return lut;
}

// The whole tree, its options bound to `cl`'s fields; the subcommands in the order --help lists.
Subcommands add_subcommands(CLI::App& app, CommandLine& cl)
{
    app.formatter(std::make_shared<HelpFormatter>()); // before the subcommands: they copy it
    app.add_flag("--version", "the version and the headless backends with their renderers");
    app.require_subcommand(1);
    // A later --size (say) overrides an earlier one, as in most tools: scripts append overrides.
    // Set before the subcommands are added: they take the defaults they find.
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    return {
        {Command::render, add_render(app, cl)},     {Command::window, add_window(app, cl.window)},
        {Command::eval, add_eval(app, cl)},         {Command::compare, add_compare(app, cl)},
        {Command::bench, add_bench(app, cl)},       {Command::stability, add_stability(app, cl)},
        {Command::lut, add_lut(app, cl.lut)},       {Command::albedo, add_albedo(app, cl.albedo)},
        {Command::truth, add_truth(app, cl.truth)}, {Command::plot, add_plot(app, cl.plot)},
        {Command::check, add_check(app, cl.check)}};
}

} // namespace

CommandLine parse_command_line(int argc, const char* const* argv, std::ostream& help)
{
    CommandLine cl;
    if (argc == 2 && std::string(argv[1]) == "--version") {
        cl.command = Command::version;
        return cl;
    }
    CLI::App app{"onlab: a laboratory for the Oren-Nayar rough-diffuse reflectance model"};
    const Subcommands subs = add_subcommands(app, cl);
    refuse_bad_first_word(argc, argv, subs);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ExtrasError& e) {
        throw UsageError(explain_extras(argc, argv, subs, e.what()));
    } catch (const CLI::CallForHelp& h) {
        cl.help_exit = app.exit(h, help);
        return cl;
    } catch (const CLI::CallForAllHelp& h) {
        cl.help_exit = app.exit(h, help);
        return cl;
    } catch (const CLI::CallForVersion& h) {
        cl.help_exit = app.exit(h, help);
        return cl;
    } catch (const CLI::ParseError& p) {
        throw UsageError(p.what());
    }
    refuse_empty_values(app);
    for (const auto& [command, sub] : subs)
        if (sub->parsed())
            cl.command = command;
    return cl;
}

} // namespace onlab
