// onlab check's measurement: the grid, reciprocity, the extreme regions and the white furnace,
// over the shader's values in batches; the cost in the bench frame for the GLSL.
#include "studies/check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <new>
#include <tuple>

#include "base/errors.h"
#include "brdf/albedo.h"
#include "brdf/angle_grid.h"
#include "brdf/error_units.h"
#include "brdf/extreme_regions.h"
#include "studies/bench.h"
#include "studies/stability.h"

namespace onlab {

namespace {

const glm::dvec3 kNormal(0, 0, 1);
constexpr double kAlbedoSlack = 1e-4;

// The sweep: the dense grid's sigmas, in their order there.
std::vector<double> grid_sigmas(const std::vector<Angles>& grid)
{
    std::vector<double> sigmas;
    for (const Angles& a : grid)
        if (std::find(sigmas.begin(), sigmas.end(), a.sigma) == sigmas.end())
            sigmas.push_back(a.sigma);
    return sigmas;
}

void count_value(CheckReport& r, double v)
{
    r.nan += std::isnan(v);
    r.inf += std::isinf(v);
    r.negative += v < 0;
}

void sigma0_and_counts(CheckReport& r, const std::vector<Angles>& grid,
                       const std::vector<double>& u)
{
    for (size_t k = 0; k < grid.size(); ++k) {
        count_value(r, u[k]);
        if (grid[k].sigma != 0 || !std::isfinite(u[k]))
            continue;
        // Lambert: rho cos(theta_i) / pi, the light's cosine being l.z in eval's convention.
        const double lambert = grid[k].rho * std::max(0.0, std::cos(grid[k].theta_i)) / M_PI;
        const double e = error_units(u[k], lambert, grid[k].rho);
        double& max =
            near_grazing(grid[k]) ? r.sigma0_vs_lambert_max_grazing : r.sigma0_vs_lambert_max;
        max = std::max(max, e);
    }
    r.sigma0_vs_lambert_max_grazing =
        std::max(r.sigma0_vs_lambert_max_grazing, r.sigma0_vs_lambert_max);
}

// f_r(l, v) against f_r(v, l): the grid holds both, theta_i and theta_r being the same list.
void reciprocity(CheckReport& r, const std::vector<Angles>& grid, const std::vector<double>& u)
{
    std::map<std::tuple<double, double, double, double, double>, size_t> index;
    for (size_t k = 0; k < grid.size(); ++k)
        index[{grid[k].theta_i, grid[k].theta_r, grid[k].phi, grid[k].sigma, grid[k].rho}] = k;
    for (size_t k = 0; k < grid.size(); ++k) {
        const Angles& a = grid[k];
        if (near_grazing(a) || a.theta_i >= a.theta_r)
            continue;
        const size_t j = index.at({a.theta_r, a.theta_i, a.phi, a.sigma, a.rho});
        const double f = u[k] / std::cos(a.theta_i), g = u[j] / std::cos(a.theta_r);
        if (std::isfinite(f) && std::isfinite(g))
            r.reciprocity_max = std::max(r.reciprocity_max, error_units(f, g, a.rho));
    }
}

// Each region's breaks: counts, the worst error against the closest model's reference, and
// every model's worst off-grazing error (the verdict's, whichever model it is against).
void regions(CheckReport& r, const ShaderBatch& shader)
{
    const std::vector<Region> all = extreme_regions();
    std::vector<EvalPoint> points;
    for (const Region& region : all)
        for (const Probe& p : region.probes)
            points.push_back({p.l, p.v, p.sigma, p.rho});
    const std::vector<double> u = shader(points);
    size_t k = 0;
    for (const Region& region : all) {
        RegionCheck c;
        c.name = region.name;
        c.probes = region.probes.size();
        for (const Probe& p : region.probes) {
            const double v = u[k++];
            c.nan += std::isnan(v);
            c.inf += std::isinf(v);
            c.negative += v < 0;
            if (!std::isfinite(v))
                continue;
            const bool away = zone_of(p) == kAway;
            for (size_t m = 0; m < r.against.size(); ++m) {
                ModelError& e = r.against[m];
                const double ref = evaluate(e.model, kNormal, p.l_ref, p.v_ref, p.sigma, p.rho);
                const double err = error_units(v, ref, p.rho);
                if (away)
                    e.region_max = std::max(e.region_max, err);
                if (m == r.closest) {
                    double& worst = away ? c.worst_away : c.worst_grazing;
                    worst = std::max(worst, err);
                }
            }
        }
        r.nan += c.nan;
        r.inf += c.inf;
        r.negative += c.negative;
        r.regions.push_back(c);
    }
}

} // namespace

std::vector<Model> check_candidates()
{
    std::vector<Model> models;
    for (const Model& m : all_models())
        if (!m.lut)
            models.push_back(m);
    return models;
}

const ModelError* CheckReport::find(const Model& m) const
{
    for (const ModelError& e : against)
        if (e.model == m)
            return &e;
    return nullptr;
}

// The quadrature of brdf/albedo.h (directional_albedo_batched) run twice per sigma and theta_i:
// a first pass gathers its nodes, one batch evaluates every node of every sigma, a second pass
// hands each call its values back.
std::vector<AlbedoCheck> furnace_albedo(const ShaderBatch& shader,
                                        const std::vector<double>& sigmas)
{
    using Nodes = std::vector<std::pair<glm::dvec3, glm::dvec3>>;
    const double thetas_deg[] = {0, 15, 30, 45, 60, 70, 80, 85, 89};
    std::vector<EvalPoint> points;
    for (double s : sigmas)
        for (double t : thetas_deg)
            directional_albedo_batched(
                [&](const Nodes& nodes) {
                    for (const auto& [l, v] : nodes)
                        points.push_back({l, v, s, 1.0});
                    return std::vector<double>(nodes.size(), 0.0);
                },
                t * M_PI / 180);
    const std::vector<double> u = shader(points);
    size_t k = 0;
    std::vector<AlbedoCheck> out;
    for (double s : sigmas) {
        AlbedoCheck a;
        a.sigma = s;
        for (double t : thetas_deg) {
            const Albedo e = directional_albedo_batched(
                [&](const Nodes& nodes) {
                    k += nodes.size();
                    for (size_t j = k - nodes.size(); j < k; ++j) // the verdict counts them too
                        a.nan += std::isnan(u[j]), a.inf += std::isinf(u[j]),
                            a.negative += u[j] < 0;
                    return std::vector<double>(u.begin() + (k - nodes.size()), u.begin() + k);
                },
                t * M_PI / 180);
            if (!(e.value - e.error <= 1 + kAlbedoSlack))
                a.exceeds_at_deg.push_back(t);
            if (std::isfinite(a.max) && !(e.value <= a.max)) // a NaN, once met, stays
                a.max = e.value, a.theta_i_deg = t, a.error = e.error;
        }
        // Beyond the quadrature's bound and the float evaluation's noise (~1e-6 of the sum); a
        // NaN albedo exceeds too.
        a.exceeds = !(a.max - a.error <= 1 + kAlbedoSlack);
        out.push_back(a);
    }
    return out;
}

CheckReport measure_check(const ShaderBatch& shader, const std::string& name)
{
    const std::vector<Angles> grid = dense_angle_grid();
    const std::vector<double> u = shader(eval_points(grid));
    CheckReport r;
    r.name = name;
    r.sigmas = grid_sigmas(grid);
    r.grid_points = grid.size();
    sigma0_and_counts(r, grid, u);
    fit_models(r, u);
    reciprocity(r, grid, u);
    regions(r, shader);
    r.albedo = furnace_albedo(shader, r.sigmas);
    for (const AlbedoCheck& a : r.albedo) {
        r.nan += a.nan;
        r.inf += a.inf;
        r.negative += a.negative;
        if (std::isfinite(r.albedo_max) && !(a.max <= r.albedo_max))
            r.albedo_max = a.max;
    }
    return r;
}

bool check_passes(const CheckReport& r, const Model& model, double tolerance)
{
    const ModelError* e = r.find(model);
    if (!e)
        throw UsageError("--against '" + model.name() + "': not a model check compares with (" +
                         join_names(check_candidates()) + ")");
    return std::max(e->max, e->region_max) <= tolerance && r.nan == 0 && r.inf == 0 &&
           r.negative == 0;
}

// The frame time of the shader's rows over lambert's and the closest model's, in one bench run.
void measure_cost(CheckReport& r, const platform::HeadlessContext& context,
                  const ShaderLibrary& library, const Model& model, const CheckCostOptions& cost)
{
    BenchOptions o;
    o.width = cost.width;
    o.height = cost.height;
    o.frames = cost.frames;
    o.timing_only = true;
    o.models = {model, r.closest_model().model};
    const BenchReport bench = run_bench(context, library, o);
    const auto row_of = [&](const Model& m) -> const BenchRow* {
        for (const BenchRow& row : bench.rows)
            if (row.model == m)
                return &row;
        return nullptr;
    };
    const auto ms = [&](const Model& m) { return row_of(m) ? row_of(m)->ms_median : NAN; };
    r.cost_ratio_to_lambert = ms(model) / ms({ModelId::lambert});
    r.cost_ratio_to_closest = ms(model) / ms(r.closest_model().model);
    if (const BenchRow* row = row_of(model))
        r.cost_shading_ratio_to_lambert = row->shading_ratio_to_lambert;
}

CheckReport check_gl(const platform::HeadlessContext& context, const ShaderLibrary& library,
                     const Model& model, const EvalOptions& options,
                     const std::optional<CheckCostOptions>& cost)
{
    const GlEvaluator evaluator(library, {model}, options);
    const ShaderBatch shader = [&](const std::vector<EvalPoint>& points) {
        const std::vector<float> v = evaluator.evaluate(points).front();
        return std::vector<double>(v.begin(), v.end());
    };
    CheckReport r = measure_check(shader, model.name());
    r.renderer = context.description();
    if (!cost)
        return r;
    try {
        measure_cost(r, context, library, model, *cost);
    } catch (const std::bad_alloc&) {
        throw; // out of memory is the whole check's failure, not a cost the report leaves out
    } catch (const std::exception& e) {
        // A frame the bench cannot draw (the renderer refusing a model): the report says so
        // rather than lose every other figure.
        r.cost_note = e.what();
    }
    return r;
}

} // namespace onlab
