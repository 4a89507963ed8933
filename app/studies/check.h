// `onlab check`: one shader measured against the paper's models with onlab's instruments (the
// dense grid, the extreme regions, the white furnace, the bench frame), in pi Lr/(rho E0).
// The measurement takes the shader as a batch of values at given points, so that the figures
// are computed the same way from the GLSL (check_gl) and from C++ stand-ins (the tests').
#pragma once

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "brdf/angle_grid.h"
#include "brdf/models.h"
#include "gl/shader_source.h"
#include "platform/headless.h"
#include "render/eval_gl.h"

namespace onlab {

// The shader checked: Lr/E0 at each point (n = +z), however it is evaluated.
using ShaderBatch = std::function<std::vector<double>(const std::vector<EvalPoint>&)>;

// A point the shader was evaluated at, as a failing verdict names it: the angles in degrees (of
// the directions the shader was given), sigma in radians, and the shader's value there.
struct CheckPoint {
    std::string where; // "the dense grid", "the region \"NAME\"", "the white furnace"
    double theta_i_deg = 0, theta_r_deg = 0, phi_deg = 0, sigma = 0, rho = 0;
    double value = 0;       // the shader's Lr/E0
    double reference = NAN; // the model's, where the point is an error's
    bool beyond_domain = false;
};

// A point of the dense grid, and one given as directions (n = +z; a region's probe, a furnace
// node).
CheckPoint point_at(const Angles& a, double value, const std::string& where);
CheckPoint point_at(const glm::dvec3& l, const glm::dvec3& v, double sigma, double rho,
                    double value, const std::string& where);

// The shader's NaN, Inf and negative values over some points: how many, where the first NaN and
// the first Inf are, and where the most negative value is (-Inf counts as Inf and negative).
struct ValueFaults {
    size_t nan = 0, inf = 0, negative = 0;
    std::optional<CheckPoint> nan_at, inf_at, negative_at;

    // `at()` makes the point only for a value that is one (the dense grid has 371 800).
    template <typename At> void add(double v, At&& at)
    {
        if (std::isfinite(v) && v >= 0)
            return;
        nan += std::isnan(v);
        inf += std::isinf(v);
        negative += v < 0;
        if (std::isnan(v) && !nan_at)
            nan_at = at();
        if (std::isinf(v) && !inf_at)
            inf_at = at();
        if (v < 0 && !(negative_at && negative_at->value <= v))
            negative_at = at();
    }
    // `later`'s counts, and its points where these come first (NaN, Inf) or are not as low.
    void add(const ValueFaults& later);
    size_t total() const { return nan + inf + negative; }
};

// One model's error against the shader, off grazing (both theta <= kGrazingDeg) and at grazing.
struct ModelError {
    Model model;
    double max = 0, rms = 0;       // off grazing
    CheckPoint max_at;             // where max is
    double max_grazing = 0;        // every point with a direction beyond kGrazingDeg
    std::vector<double> sigma_max; // off grazing, per sigma of CheckReport::sigmas
    std::vector<double> sigma_rms;
    // After the best scale and sigma mapping for this model (how `closest` is chosen).
    double corrected_rms = 0, corrected_max = 0;
    double scale = 1;                // the user's values times this match the model best
    std::vector<double> best_sigmas; // per sigma of CheckReport::sigmas
    // The extreme regions' worst error against this model off grazing (finite values only), over
    // the probes within onlab's domain: the verdict's bound covers them as well as the grid.
    double region_max = 0;
    CheckPoint region_max_at;
    // The same over the probes beyond the domain (brdf/extreme_regions.h, beyond_domain): in the
    // verdict only when asked for.
    double beyond_max = 0;
    CheckPoint beyond_max_at;
};

// Where a region breaks: counts over its probes, and the worst error against the closest model,
// the probes within onlab's domain and those beyond it apart.
struct RegionCheck {
    std::string name;
    size_t probes = 0, beyond_probes = 0;
    ValueFaults faults, beyond_faults;
    double worst_away = 0, worst_grazing = 0; // pi Lr/(rho E0), finite values only
    double beyond_worst_away = 0, beyond_worst_grazing = 0;
};

struct AlbedoCheck {
    double sigma = 0, max = 0, theta_i_deg = 0; // the largest over theta_i, and where
    double error = 0;                           // the quadrature's bound at that theta_i
    bool exceeds = false;                       // max - error > 1
    std::vector<double> exceeds_at_deg;         // every theta_i where value - error > 1
    ValueFaults faults;                         // over the quadrature's nodes, this sigma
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
    size_t grid_points = 0;
    ValueFaults faults; // the grid, the regions' probes within onlab's domain and the furnace
    size_t beyond_probes = 0;
    ValueFaults beyond_faults; // the regions' probes beyond the domain, reported apart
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

// The verdict against a model: pass, or why not.
struct CheckVerdict {
    bool pass = true;
    double tolerance = 0;
    bool beyond_domain = false; // the probes beyond onlab's domain were counted
    // A fail's first reason: "nan", "inf" or "negative" (the first NaN, the first Inf, the most
    // negative value; in that order), else "error" (the largest error, over the tolerance).
    std::string kind;
    std::optional<CheckPoint> at;
    double error = 0;   // the largest error counted, pass or fail
    std::string reason; // one line, kind and point in words; empty on a pass
};

// The verdict against `model`: pass when its off-grazing max, over the grid and the extreme
// regions, is within `tolerance` and the shader gave no NaN, Inf or negative value anywhere;
// the regions' probes beyond onlab's domain count only with `beyond_domain`. Throws UsageError if
// `model` is not measured.
CheckVerdict check_verdict(const CheckReport& report, const Model& model, double tolerance,
                           bool beyond_domain = false);
bool check_passes(const CheckReport& report, const Model& model, double tolerance,
                  bool beyond_domain = false);

// A point in words, the shader's numbers as they are ("NaN", "-Inf", every digit that tells
// the double apart): "theta_i = 0 deg, theta_r = ..., rho = 0.8, in the region \"...\"".
std::string describe(const CheckPoint& p);
// A number as it is: the fewest digits that read back as the same double; "NaN", "Inf", "-Inf".
std::string exact_number(double v);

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
                           const std::optional<CheckVerdict>& verdict);
std::string check_json(const CheckReport& report, const std::optional<Model>& against,
                       const std::optional<CheckVerdict>& verdict);

} // namespace onlab
