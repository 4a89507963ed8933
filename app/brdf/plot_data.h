// The BRDF plot's samples, shared by the window's plot (ui/brdf_plot) and `onlab plot` (a PNG
// without a window): each curve is the double reference, evaluate(), at eval's input convention
// (n = +z, l in the xz-plane), so that every plotted value is a value `onlab eval --backend cpu`
// gives for the same row, times pi.
#pragma once

#include <string>
#include <vector>

#include "brdf/models.h"

namespace onlab {

// What the plot's x axis is.
enum class PlotAxis {
    theta_r, // the view angle in the plane of incidence, at a fixed theta_i (also the polar plot)
    theta_i  // the light's angle in the plane of incidence, at a fixed view
};

// One sample: the signed angle on the x axis (degrees; negative is the far side of the normal,
// phi = 180 deg), eval's inputs for it (radians), and the plotted value pi Lr/E0, the radiance a
// render shows (E0 = pi).
struct PlotSample {
    double x_deg;
    double theta_i, theta_r, phi;
    double value;
};

struct PlotCurve {
    Model model;
    double sigma;     // radians
    double fixed_deg; // theta_i of a theta_r curve, theta_r of a theta_i curve
    std::vector<PlotSample> samples;
};

// The signed angles sampled, from -89 to 89 degrees a degree apart: grazing (90) is left out,
// where every model gives 0 or its limit and the curve would only drop to the axis.
std::vector<double> plot_angles_deg();

// A curve of model m at roughness sigma and albedo rho: against theta_r with the light at
// fixed_deg (PlotAxis::theta_r), or against theta_i with the viewer at fixed_deg.
PlotCurve plot_curve(Model m, double sigma, double rho, PlotAxis axis, double fixed_deg);

} // namespace onlab
