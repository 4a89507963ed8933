// `onlab compare`'s measurement: each model's error against a reference model in C++ double,
// over the dense angle grid, with the models evaluated in C++ double or in the GLSL.
#pragma once

#include <cstddef>
#include <vector>

#include "base/stats.h"
#include "brdf/angle_grid.h"
#include "brdf/models.h"
#include "gl/shader_source.h"
#include "platform/headless.h"
#include "render/eval_gl.h"

namespace onlab {

// One model's error in pi Lr/(rho E0) (error_units). A non-finite value of the model is counted
// apart (non_finite) and left out of max and RMS.
struct ModelComparison {
    Model model;
    ErrorAccumulator all;  // over the whole grid; all.worst indexes dense_angle_grid()
    ErrorAccumulator away; // over the points with neither direction near grazing (near_grazing)
    Angles worst{};        // the grid point of all.max; meaningful where all.count > 0
};

struct CompareReport {
    Model reference;
    std::size_t points = 0; // the grid's
    std::vector<ModelComparison> models;
};

// values[m][k]: models[m] at dense_angle_grid()[k], however it was evaluated.
CompareReport compare_values(const std::vector<Model>& models, const Model& reference,
                             const std::vector<std::vector<double>>& values);

// The models' C++ double path against the reference.
CompareReport compare_cpu(const std::vector<Model>& models, const Model& reference);

// The models' GLSL, evaluated in `context` (current on this thread), against the reference.
// User models' values are their own, unclamped; `options` carries their --param values.
CompareReport compare_gl(const platform::HeadlessContext& context, const ShaderLibrary& library,
                         const std::vector<Model>& models, const Model& reference,
                         const EvalOptions& options = {});

} // namespace onlab
