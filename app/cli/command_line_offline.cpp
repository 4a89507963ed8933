// albedo, truth and plot: the subcommands that evaluate models away from the renderer.
#include "cli/command_line_parts.h"

#include "brdf/models.h"
#include "cli/energy.h"
#include "cli/user_options.h"

namespace onlab::detail {

std::string model_help()
{
    return "comma-separated models: " + join_names(all_models()) +
           ", or file:PATH (a GLSL file defining user_brdf, docs/user-shaders.md)";
}

CLI::App* add_albedo(CLI::App& app, AlbedoArgs& a)
{
    CLI::App* albedo = app.add_subcommand(
        "albedo", "each model's directional albedo E(theta_i) as CSV, and the white furnace");
    albedo->add_option("--models", a.models, model_help())
        ->type_name(kList)
        ->default_str(default_albedo_models());
    albedo->add_option("--sigmas", a.sigmas, "roughness sigma in radians, 0 to 1e6")
        ->type_name(kList)
        ->default_str(kDefaultAlbedoSigmas);
    albedo
        ->add_option("--roughness", a.roughness,
                     "roughness as r in [0, 0.9) (docs/roughness.md), instead of --sigmas")
        ->type_name(kList);
    albedo->add_option("--rho", a.rho, "albedo in [0, 1]")
        ->type_name(kNumber)
        ->capture_default_str();
    albedo->add_option("--angles", a.angles, "theta_i in radians, within [0, pi/2)")
        ->type_name(kList)
        ->default_str("0 to 85 deg by 5, and 89 deg");
    albedo->add_option("--markdown", a.markdown, "write the white-furnace table as Markdown")
        ->type_name(kPath);
    albedo
        ->add_option("--backend", a.backend,
                     "cpu (the double reference) or gl (the GLSL, headless: user models too)")
        ->type_name("cpu|gl")
        ->capture_default_str();
    albedo->add_option("--glsl-dir", a.glsl_dir, "shader directory (--backend gl)")
        ->type_name("DIR");
    albedo->add_option("--platform", a.platform, "headless GL of --backend gl: osmesa or egl")
        ->type_name("osmesa|egl");
    add_user_options(albedo, a.params, a.limits, &a.timeout);
    return albedo;
}

CLI::App* add_truth(CLI::App& app, TruthArgs& t)
{
    CLI::App* truth = app.add_subcommand(
        "truth", "simulate the paper's V-cavity surface (Monte Carlo) on eval's CSV from stdin");
    truth->add_option("--samples", t.samples, "samples per row")
        ->type_name(kCount)
        ->capture_default_str();
    truth->add_option("--seed", t.seed, "random seed: the same seed gives the same bytes")
        ->type_name(kCount)
        ->capture_default_str();
    truth->add_option("--threads", t.threads, "worker threads (default: every CPU)")
        ->type_name(kCount);
    truth
        ->add_option("--slope-density", t.density,
                     "solid-angle (the paper's integral: exp(-t^2/2s^2) sin t) or angle "
                     "(exp(-t^2/2s^2))")
        ->type_name("solid-angle|angle")
        ->capture_default_str();
    truth->add_flag("--two-bounce", t.two_bounce,
                    "also truth_2bounce,stderr_2bounce: at most one inter-reflection (the paper's "
                    "L1 + L2)");
    truth->footer("Input: eval's CSV (onlab eval --help), with theta_i and theta_r within "
                  "[0, pi/2]: light and viewer above the surface.");
    return truth;
}

CLI::App* add_plot(CLI::App& app, PlotArgs& p)
{
    CLI::App* plot = app.add_subcommand(
        "plot", "the window's BRDF plot as a PNG: radiance against theta_r, polar, or theta_i");
    plot->add_option("--out", p.out, "output .png")->type_name(kPath)->capture_default_str();
    plot->add_option("--kind", p.kind,
                     "plane (against theta_r in the plane of incidence), polar (the same in "
                     "polar form), theta-i (against the light's angle, view fixed)")
        ->type_name("plane|polar|theta-i")
        ->capture_default_str();
    plot->add_option("--models", p.models, "curves, " + model_help())
        ->type_name(kList)
        ->capture_default_str();
    plot->add_option("--sigmas", p.sigmas, "roughness sigma in radians, 0 to 1e6")
        ->type_name(kList)
        ->default_str("0.5");
    plot->add_option("--roughness", p.roughness,
                     "roughness as r in [0, 0.9) (docs/roughness.md), instead of --sigmas")
        ->type_name(kList);
    plot->add_option("--rho", p.rho, "albedo in [0, 1]")->type_name(kNumber)->capture_default_str();
    plot->add_option("--theta-i", p.theta_i, "plane and polar: the light's angles, degrees")
        ->type_name(kList)
        ->capture_default_str();
    plot->add_option("--view", p.view, "theta-i: the view's angles from the normal, degrees")
        ->type_name(kList)
        ->capture_default_str();
    plot->add_option("--size", p.size, "image size in pixels")
        ->type_name(kSize)
        ->capture_default_str();
    plot->add_option("--csv", p.csv,
                     "also the plotted values: eval's inputs (radians) and pi Lr/E0 per sample")
        ->type_name(kPath);
    return plot;
}

} // namespace onlab::detail
