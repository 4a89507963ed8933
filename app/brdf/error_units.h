// The error unit of every report: |a - b| in pi Lr/(rho E0), an error as a fraction of what a
// Lambert surface of the same albedo shows facing the light.
#pragma once

#include <cmath>

#include "base/numbers.h"

namespace onlab {

inline double error_units(double a, double b, double rho)
{
    // Below rho = 1e-3 the unit would magnify float noise without bound: report pi Lr/E0 there.
    return std::abs(a - b) * kPi / (rho >= 1e-3 ? rho : 1.0);
}

} // namespace onlab
