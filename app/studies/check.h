// `onlab check`: one shader measured against the paper's models with onlab's instruments (the
// dense grid, the extreme regions, the white furnace, the bench frame), in pi Lr/(rho E0).
// The measurement takes the shader as a batch of values at given points, so that the figures
// are computed the same way from the GLSL (check_gl) and from C++ stand-ins (the tests').
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "brdf/models.h"
#include "gl/shader_source.h"
#include "platform/headless.h"
#include "render/eval_gl.h"

namespace onlab {

// The shader checked: Lr/E0 at each point (n = +z), however it is evaluated.
using ShaderBatch = std::function<std::vector<double>(const std::vector<EvalPoint>&)>;

// One model's error against the shader, off grazing (both theta <= kGrazingDeg) and at grazing.
struct ModelError {
    Model model;
    double max = 0, rms = 0;       // off grazing
    double max_grazing = 0;        // every point with a direction beyond kGrazingDeg
    std::vector<double> sigma_max; // off grazing, per sigma of CheckReport::sigmas
    std::vector<double> sigma_rms;
    // After the best scale and sigma mapping for this model (how `closest` is chosen).
    double corrected_rms = 0, corrected_max = 0;
    double scale = 1;                // the user's values times this match the model best
    std::vector<double> best_sigmas; // per sigma of CheckReport::sigmas
    // The extreme regions' worst error against this model off grazing (finite values only): the
    // verdict's bound covers them as well as the grid.
    double region_max = 0;
};

// Where a region breaks: counts over its probes, and the worst error against the closest model.
struct RegionCheck {
    std::string name;
    size_t probes = 0, nan = 0, inf = 0, negative = 0;
    double worst_away = 0, worst_grazing = 0; // pi Lr/(rho E0), finite values only
};

struct AlbedoCheck {
    double sigma = 0, max = 0, theta_i_deg = 0; // the largest over theta_i, and where
    double error = 0;                           // the quadrature's bound at that theta_i
    bool exceeds = false;                       // max - error > 1
    std::vector<double> exceeds_at_deg;         // every theta_i where value - error > 1
    size_t nan = 0, inf = 0, negative = 0;      // over the quadrature's nodes, this sigma
};

struct CheckReport {
    std::string name, renderer;
    std::vector<double> sigmas; // the dense grid's, the sweep of every per-sigma figure
    double sigma0_vs_lambert_max = 0, sigma0_vs_lambert_max_grazing = 0;
    std::vector<ModelError> against; // every built-in model, in all_models() order
    size_t closest = 0;              // index into against
    double law_c = 1, law_p = 1;     // sigma' = c sigma^p for the closest model
    size_t law_points = 0;           // the sweep's sigmas the law was fitted over
    double reciprocity_max = 0;      // pi |f_r(l, v) - f_r(v, l)| / rho, off grazing
    size_t grid_points = 0, nan = 0, inf = 0, negative = 0; // grid, regions and furnace
    std::vector<RegionCheck> regions;
    std::vector<AlbedoCheck> albedo;
    double albedo_max = 0;
    // Whole-frame median times over lambert's and the closest model's (the unlit floor
    // included), and the shading's own ratio (frame above the floor) where the bench shows it.
    std::optional<double> cost_ratio_to_lambert, cost_ratio_to_closest;
    std::optional<double> cost_shading_ratio_to_lambert;
    std::string cost_note; // why the cost is missing, where it was asked for

    const ModelError& closest_model() const { return against[closest]; }
    const ModelError* find(const Model& m) const;
};

// The candidates of `against` and `closest`: every built-in model without a table (a +lut
// model's reference is its function's, so it would only repeat a row).
std::vector<Model> check_candidates();

// Items 1-7 of the report (all but the cost and the image): the shader evaluated in batches.
CheckReport measure_check(const ShaderBatch& shader, const std::string& name);

// The closest model's sigma mapping, its law and scale: filled into `report` from the shader's
// values on the dense grid (values[k] at dense_angle_grid()[k]). Part of measure_check.
void fit_models(CheckReport& report, const std::vector<double>& values);

// The white-furnace albedo per sigma through batches: the quadrature of brdf/albedo.h, its
// directions gathered first and evaluated in one batch.
std::vector<AlbedoCheck> furnace_albedo(const ShaderBatch& shader,
                                        const std::vector<double>& sigmas);

// The verdict against `model`: pass when its off-grazing max, over the grid and the extreme
// regions, is within `tolerance` and the shader gave no NaN, Inf or negative value anywhere. Throws
// UsageError if `model` is not measured.
bool check_passes(const CheckReport& report, const Model& model, double tolerance);

struct CheckCostOptions {
    int width = 640, height = 360, frames = 10;
};

// The whole report, `model`'s GLSL evaluated in `context` (current on this thread) with
// `options` (a user model's parameters and limits), its cost timed in the bench frame unless
// `cost` is empty.
CheckReport check_gl(const platform::HeadlessContext& context, const ShaderLibrary& library,
                     const Model& model, const EvalOptions& options,
                     const std::optional<CheckCostOptions>& cost);

std::string check_markdown(const CheckReport& report, const std::optional<Model>& against,
                           std::optional<bool> verdict);
std::string check_json(const CheckReport& report, const std::optional<Model>& against,
                       std::optional<double> tolerance, std::optional<bool> verdict);

} // namespace onlab
