// Measures every model in every extreme region, on the C++ float path and in the GLSL, against
// the double reference of the function the model implements (a +lut model: the function its
// table approximates). Behind `onlab stability` and tests/studies/test_stability.cpp.
#pragma once

#include <string>
#include <vector>

#include "brdf/extreme_regions.h"
#include "brdf/models.h"
#include "gl/shader_source.h"
#include "platform/headless.h"
#include "render/eval_gl.h"

namespace onlab {

struct StabilityCell {
    size_t count = 0, non_finite = 0, negative = 0;
    double max_abs = 0; // pi Lr/(rho E0), see error_units
    double max_rel = 0; // |a - b| / |b|, where the reference is at least 1e-4 in those units
    Probe worst{};      // where max_abs occurs
    double worst_value = 0, worst_reference = 0;
};

// A region's probes split by how far from the normal they reach: both directions within
// kGrazingDeg of it ("away"), or either beyond ("grazing", where looser bounds are stated).
enum Zone { away = 0, grazing = 1 };

struct StabilityCells {
    StabilityCell zone[2];
};

struct StabilityReport {
    std::vector<Model> models;
    std::vector<Region> regions;
    // [model][region]
    std::vector<std::vector<StabilityCells>> cpu_float, gl;
    std::string renderer;
    Model user_reference{ModelId::on_full}; // what user models are measured against
};

Zone zone_of(const Probe& p);

// A user model (file:PATH) has no C++ path and no reference of its own: its GLSL half is measured
// against user_reference's double reference, and its float half is left empty (count 0, shown
// as "-"). eval carries the user models' --param values.
struct StabilityOptions {
    EvalOptions eval;
    Model user_reference{ModelId::on_full};
};

// The GL side runs in `context`, current on this thread.
StabilityReport measure_stability(const platform::HeadlessContext& context,
                                  const ShaderLibrary& library, const std::vector<Model>& models,
                                  const StabilityOptions& options = {});

std::string stability_markdown(const StabilityReport& report);
std::string stability_json(const StabilityReport& report);

} // namespace onlab
