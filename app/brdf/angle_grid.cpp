// The comparison grids.
#include "brdf/angle_grid.h"

#include <algorithm>
#include <cmath>

#include "base/numbers.h"

namespace onlab {

std::vector<Angles> dense_angle_grid()
{
    std::vector<double> thetas;
    for (int d = 0; d <= 90; d += 5)
        thetas.push_back(d * kPi / 180);
    for (double near : {1e-6, 1e-3, 0.02}) // near the normal
        thetas.push_back(near);
    for (double deg : {88.0, 89.0, 89.9, 89.99}) // near grazing
        thetas.push_back(deg * kPi / 180);
    const double sigmas[] = {0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0, 1.2, kPi / 2};
    std::vector<Angles> grid;
    for (double ti : thetas)
        for (double tr : thetas)
            for (int p = 0; p <= 24; ++p)
                for (double s : sigmas)
                    for (double rho : {1.0, 0.5})
                        grid.push_back({ti, tr, p * kPi / 12, s, rho});
    return grid;
}

bool near_grazing(const Angles& a)
{
    return std::max(a.theta_i, a.theta_r) > kGrazingDeg * kPi / 180 + 1e-9;
}

std::vector<glm::dvec3> disc_normals(int k)
{
    std::vector<glm::dvec3> normals;
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
            const double x = (i + 0.5) / k * 2 - 1, y = (j + 0.5) / k * 2 - 1;
            if (x * x + y * y < 1)
                normals.push_back({x, y, std::sqrt(1 - x * x - y * y)});
        }
    return normals;
}

} // namespace onlab
