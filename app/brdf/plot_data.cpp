// The BRDF plot's samples from the double reference.
#include "brdf/plot_data.h"

#include <cmath>

#include "base/numbers.h"

namespace onlab {

std::vector<double> plot_angles_deg()
{
    std::vector<double> a;
    for (int k = -89; k <= 89; ++k)
        a.push_back(k);
    return a;
}

PlotCurve plot_curve(Model m, double sigma, double rho, PlotAxis axis, double fixed_deg)
{
    PlotCurve c{m, sigma, fixed_deg, {}};
    const double fixed = std::abs(fixed_deg) * kPi / 180;
    for (double x : plot_angles_deg()) {
        // A negative angle is on the far side of the normal from the positive one: phi = 180.
        const double swept = std::abs(x) * kPi / 180;
        const double phi = (x < 0) != (fixed_deg < 0) ? kPi : 0.0;
        const double ti = axis == PlotAxis::theta_r ? fixed : swept;
        const double tr = axis == PlotAxis::theta_r ? swept : fixed;
        const double value = kPi * evaluate(m, glm::dvec3(0, 0, 1), light_direction(ti),
                                            view_direction(tr, phi), sigma, rho);
        c.samples.push_back({x, ti, tr, phi, value});
    }
    return c;
}

} // namespace onlab
