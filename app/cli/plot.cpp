// onlab plot: curves from brdf/plot_data.h, drawn by render/plot_image.h.
#include "cli/plot.h"
#include "base/format.h"
#include "cli/shared_options.h"

#include <cstdio>

#include "base/errors.h"
#include "base/files.h"
#include "base/parse.h"
#include "render/image_output.h"
#include "render/plot_image.h"

namespace onlab {

namespace {

// The curves' fixed angles (degrees): --theta-i of a theta_r plot, --view of a theta_i plot.
std::vector<double> fixed_angles(const std::string& option, const std::string& text)
{
    return parse_bounded_list(option, text, "angle", 89, "is above 89 deg (grazing)");
}

std::string curve_name(const PlotJob& job, const PlotCurve& c, bool several_fixed)
{
    std::string name =
        c.model.name() + ", " +
        (job.unit == RoughnessUnit::r ? format_text("r = %.2f", fon_r_of_sigma(c.sigma))
                                      : format_text("sigma = %.2f rad", c.sigma));
    if (several_fixed)
        name += (job.axis == PlotAxis::theta_r ? ", theta_i " : ", view ") +
                format_text("%.0f deg", c.fixed_deg);
    return name;
}

} // namespace

PlotJob plot_job(const PlotArgs& a)
{
    PlotJob job;
    if (a.kind == "polar")
        job.polar = true;
    else if (a.kind == "theta-i")
        job.axis = PlotAxis::theta_i;
    else if (a.kind != "plane")
        throw UsageError("--kind '" + printable(a.kind) +
                         "': plane (against theta_r), polar or theta-i expected" +
                         did_you_mean(a.kind, {"plane", "polar", "theta-i"}));
    const std::vector<Model> models =
        for_option("--models", [&] { return parse_model_list(a.models); });
    std::vector<double> sigmas{0.5};
    if (const auto given = sigmas_or_roughness(a.sigmas, a.roughness, "the curves")) {
        sigmas = given->sigmas;
        job.unit = given->unit;
    }
    job.rho = parse_rho("--rho", a.rho);
    // Both checked, whichever the kind uses: a bad value is refused, not silently ignored.
    const std::vector<double> lights = fixed_angles("--theta-i", a.theta_i),
                              views = fixed_angles("--view", a.view);
    const std::vector<double>& fixed = job.axis == PlotAxis::theta_r ? lights : views;
    for (double f : fixed)
        for (const Model& m : models)
            for (double s : sigmas)
                job.curves.push_back(plot_curve(m, s, job.rho, job.axis, f));
    for (const PlotCurve& c : job.curves)
        job.names.push_back(curve_name(job, c, fixed.size() > 1));
    return job;
}

std::string plot_csv(const PlotJob& job)
{
    std::string csv = "model,sigma,r,x_deg,theta_i,theta_r,phi,rho,pi_Lr_over_E0\n";
    for (const PlotCurve& c : job.curves)
        for (const PlotSample& s : c.samples)
            csv += c.model.name() + "," + format_text("%.17g", c.sigma) + "," +
                   format_text("%.17g", fon_r_of_sigma(c.sigma)) + "," +
                   format_text("%.17g", s.x_deg) + "," + format_text("%.17g", s.theta_i) + "," +
                   format_text("%.17g", s.theta_r) + "," + format_text("%.17g", s.phi) + "," +
                   format_text("%.17g", job.rho) + "," + format_text("%.17g", s.value) + "\n";
    return csv;
}

int run_plot(const PlotArgs& a)
{
    const PlotJob job = plot_job(a);
    const Size size = parse_size("--size", a.size);
    if (size.width < 400 || size.height < 300)
        throw UsageError("--size '" + a.size + "': a plot needs at least 400x300");
    for_option("--out", [&] { check_not_standard_output(a.out); });
    if (lower_extension(a.out) != ".png")
        throw UsageError("--out '" + printable(a.out) + "': a plot is written as .png");
    check_output_paths({{"--out", a.out}, {"--csv", a.csv}});
    PlotPicture p;
    p.polar = job.polar;
    p.curves = job.curves;
    p.names = job.names;
    p.light_deg = job.curves.front().fixed_deg;
    const std::string rho = format_text("%.3g", job.rho);
    if (job.axis == PlotAxis::theta_r) {
        const std::string fixed = job.curves.front().fixed_deg == job.curves.back().fixed_deg
                                      ? format_text(" at theta_i = %.0f deg", p.light_deg)
                                      : "";
        p.title =
            std::string(job.polar ? "Polar plot" : "Plane of incidence") + fixed + ", rho = " + rho;
        p.x_label = "theta_r (deg); negative: past the normal from the light (phi = 180)";
    } else {
        p.title = "Radiance against the light's angle, view fixed, rho = " + rho;
        p.x_label = "theta_i (deg); negative: the light past the normal from the viewer";
    }
    p.y_label = "pi Lr/E0 (radiance at E0 = pi)";
    Outputs outputs; // the picture and its values renamed together, or neither
    write_image(outputs, draw_plot(p, size.width, size.height), a.out,
                {{"plot", p.title}, {"y", p.y_label}, {"x", p.x_label}});
    stage_if_given(outputs, a.csv, plot_csv(job));
    outputs.commit();
    std::fprintf(stderr, "onlab: wrote %s (%zu curves)\n", a.out.c_str(), job.curves.size());
    return 0;
}

} // namespace onlab
