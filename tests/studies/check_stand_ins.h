// C++ stand-ins for shaders, and lookups into a check's report, shared by the check's unit tests
// (test_check.cpp: the analysis; test_check_verdict.cpp: the verdict and its reasons).
#pragma once

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "base/numbers.h"
#include "brdf/models.h"
#include "studies/check.h"

namespace onlab::test {

inline const glm::dvec3 kN(0, 0, 1);

// A model through evaluate(), its sigma and value changed by `sigma_of` and `scale`.
inline ShaderBatch stand_in(ModelId id, double scale, double (*sigma_of)(double))
{
    return [=](const std::vector<EvalPoint>& points) {
        std::vector<double> v;
        for (const EvalPoint& p : points)
            v.push_back(scale * evaluate({id}, kN, p.l, p.v, sigma_of(p.sigma), p.rho));
        return v;
    };
}

inline double same(double s) { return s; }
inline double squared(double s) { return s * s; }

// Oren-Nayar eq. 47 written out here, with cos(phi) left unclamped when `clamp_phi` is false, and
// sigma^2 taken in float, as a shader takes it, when `float_sigma2` is true.
inline double simple_on(const EvalPoint& p, bool clamp_phi, bool float_sigma2 = false)
{
    const double ci = p.l.z, cr = p.v.z;
    if (ci <= 0 || cr < 0)
        return 0;
    const double ti = std::acos(std::min(ci, 1.0)), tr = std::acos(std::min(cr, 1.0));
    const double s2 = float_sigma2 ? double(float(p.sigma) * float(p.sigma)) : p.sigma * p.sigma;
    const double a = 1 - 0.5 * s2 / (s2 + 0.33), b = 0.45 * s2 / (s2 + 0.09);
    const double lx = std::hypot(p.l.x, p.l.y), vx = std::hypot(p.v.x, p.v.y);
    const double cos_phi = lx > 0 && vx > 0 ? (p.l.x * p.v.x + p.l.y * p.v.y) / (lx * vx) : 0.0;
    const double c = clamp_phi ? std::max(0.0, cos_phi) : cos_phi;
    const double alpha = std::max(ti, tr), beta = std::min(ti, tr);
    return p.rho / kPi * ci * (a + b * c * std::sin(alpha) * std::tan(beta));
}

inline const ModelError& row(const CheckReport& r, ModelId id)
{
    const ModelError* e = r.find({id});
    REQUIRE(e);
    return *e;
}

inline const RegionCheck& region(const CheckReport& r, const std::string& name)
{
    for (const RegionCheck& g : r.regions)
        if (g.name == name)
            return g;
    FAIL("no region " << name);
    return r.regions.front();
}

} // namespace onlab::test
