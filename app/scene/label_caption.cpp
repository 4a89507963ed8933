// Fitting the caption under the grid: what a reader needs to know that no row or column says,
// the light's direction (and a sweep's frame).
#include <cmath>

#include "scene/label_fitter.h"

namespace onlab::detail {

namespace {

// Where the light comes from on screen, for an azimuth counter-clockwise from screen right.
const char* side_of(double phi_deg)
{
    static const char* const sides[] = {"right", "upper right", "top",    "upper left",
                                        "left",  "lower left",  "bottom", "lower right"};
    const double p = std::fmod(std::fmod(phi_deg, 360.0) + 360.0, 360.0);
    return sides[int(std::floor((p + 22.5) / 45.0)) % 8];
}

} // namespace

std::vector<std::string> light_descriptions(double theta_deg, double phi_deg)
{
    const std::string t = format_number("%.4g", theta_deg), p = format_number("%.4g", phi_deg);
    if (theta_deg == 0) // the azimuth means nothing: along the axis
        return {"light along the view axis (from behind the viewer)", "light along the view axis",
                "light 0 deg"};
    std::string where = std::string("from the ") + side_of(phi_deg);
    if (theta_deg > 90)
        where += ", behind the spheres";
    return {"light " + t + " deg from the view axis, " + where + " (azimuth " + p + " deg)",
            "light " + t + " deg from the view axis, azimuth " + p + " deg",
            "light " + t + ", " + p + " deg"};
}

void fit_caption(Fitter& f, const GridScene& scene)
{
    const double x = f.out.left + 6;
    const double y = f.frame.height - 0.5 * label_bands(f.frame.width, f.frame.height).y;
    const int top = std::max(f.font.size, f.font.min_size);
    const std::string prefix = scene.caption.empty() ? "" : scene.caption + "    ";
    for (const std::string& light : light_descriptions(scene.light_theta_deg, scene.light_phi_deg))
        for (int size = top; size >= f.font.min_size; --size) {
            const FittedLabel l = f.text(prefix + light, x, y, false, size, LabelKind::caption);
            if (f.fits({l}, {})) {
                f.place({l}, {});
                return;
            }
        }
    ++f.out.dropped;
}

} // namespace onlab::detail
