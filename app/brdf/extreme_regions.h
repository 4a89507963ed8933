// The regions where the Oren-Nayar formulas break down, as probes: the inputs a model is given
// (exactly as a GPU would see them, so possibly a few ULP off unit length) and the ideal
// directions the double reference is evaluated at. Shared by `onlab stability` and the tests.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace onlab {

struct Probe {
    glm::dvec3 l, v; // as given to the model (n = +z); float-exact where it matters
    double sigma, rho;
    glm::dvec3 l_ref, v_ref; // the unit directions they stand for, for the double reference
};

struct Region {
    std::string name;
    std::string what; // one line: which breakdown the region probes
    std::vector<Probe> probes;
};

// Every region, in the order of the stability report.
std::vector<Region> extreme_regions();

// Whether a probe lies beyond onlab's own domain, sigma in [0, kMaxSigma] (base/parse.h: what
// render, eval and scene files accept). `stability` probes there all the same (a study of
// extremes: sigma = 1e20, where sigma^2 overflows float); `check` reports such probes apart and
// its verdict leaves them out unless asked.
bool beyond_domain(const Probe& p);

} // namespace onlab
