// `onlab plot`: the window's BRDF plot without a window, as a PNG with axes, units and a legend
// (and the plotted values as CSV with --csv, in eval's columns, so that they can be checked
// against `onlab eval`).
#pragma once

#include <string>

#include "brdf/plot_data.h"
#include "brdf/roughness_units.h"

namespace onlab {

struct PlotArgs {
    std::string out = "plot.png", kind = "plane", models = "lambert,on-full,on-simple";
    std::string sigmas, roughness, rho = "0.8", theta_i = "45", view = "0", size = "1200x700";
    std::string csv;
};

// The checked options: the curves and how they are drawn.
struct PlotJob {
    bool polar = false;
    PlotAxis axis = PlotAxis::theta_r;
    std::vector<PlotCurve> curves;
    std::vector<std::string> names;
    RoughnessUnit unit = RoughnessUnit::sigma_rad;
    double rho = 0.8;
};
PlotJob plot_job(const PlotArgs& a);

// The plotted values, one row per sample: model, sigma (rad), r, the x axis' signed angle (deg),
// eval's inputs theta_i, theta_r, phi (radians) and rho, and the value pi Lr/E0.
std::string plot_csv(const PlotJob& job);

int run_plot(const PlotArgs& a);

} // namespace onlab
