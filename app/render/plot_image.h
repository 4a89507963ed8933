// `onlab plot`'s picture: curves of brdf/plot_data.h drawn with axes, units and a legend, through
// OpenImageIO (its text rendering, the labels' font), headless: no window, no GL.
#pragma once

#include <string>
#include <vector>

#include "brdf/plot_data.h"
#include "render/renderer.h"

namespace onlab {

struct PlotPicture {
    std::string title;
    std::string x_label, y_label;
    bool polar = false;   // theta_r curves as a polar plot: angle from the normal, up
    double light_deg = 0; // the polar plot marks the light's direction
    std::vector<PlotCurve> curves;
    std::vector<std::string> names; // the legend, one per curve
};

// The y axis' top: 10% over the highest value (at least 0.2, so that curves near black are not
// blown up to fill the plot), rounded up to a tick.
double plot_top(const std::vector<PlotCurve>& curves);

// The picture in linear RGB, white background. Throws EnvironmentError without the font.
Image draw_plot(const PlotPicture& p, int width, int height);

} // namespace onlab
