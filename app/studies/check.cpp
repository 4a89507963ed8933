// onlab check's measurement: the grid, reciprocity, the extreme regions and the white furnace,
// over the shader's values in batches; the cost in the bench frame for the GLSL.
#include "studies/check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <new>
#include <tuple>

#include <glm/geometric.hpp>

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

const char* const kGrid = "the dense grid";

void sigma0_and_counts(CheckReport& r, const std::vector<Angles>& grid,
                       const std::vector<double>& u)
{
    for (size_t k = 0; k < grid.size(); ++k) {
        r.faults.add(u[k], [&] { return point_at(grid[k], u[k], kGrid); });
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
// every model's worst off-grazing error (the verdict's, whichever model it is against); the
// probes beyond onlab's domain apart.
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
        const std::string where = "the region \"" + region.name + "\"";
        for (const Probe& p : region.probes) {
            const double v = u[k++];
            const bool beyond = beyond_domain(p);
            const auto at = [&] {
                CheckPoint q = point_at(p.l, p.v, p.sigma, p.rho, v, where);
                q.beyond_domain = beyond;
                return q;
            };
            ++(beyond ? c.beyond_probes : c.probes);
            (beyond ? c.beyond_faults : c.faults).add(v, at);
            if (!std::isfinite(v))
                continue;
            const bool away = zone_of(p) == Zone::away;
            for (size_t m = 0; m < r.against.size(); ++m) {
                ModelError& e = r.against[m];
                const double ref = evaluate(e.model, kNormal, p.l_ref, p.v_ref, p.sigma, p.rho);
                const double err = error_units(v, ref, p.rho);
                double& max = beyond ? e.beyond_max : e.region_max;
                if (away && err > max) {
                    max = err;
                    (beyond ? e.beyond_max_at : e.region_max_at) = at();
                    (beyond ? e.beyond_max_at : e.region_max_at).reference = ref;
                }
                if (m == r.closest) {
                    double& worst = beyond ? (away ? c.beyond_worst_away : c.beyond_worst_grazing)
                                           : (away ? c.worst_away : c.worst_grazing);
                    worst = std::max(worst, err);
                }
            }
        }
        r.faults.add(c.faults);
        r.beyond_faults.add(c.beyond_faults);
        r.beyond_probes += c.beyond_probes;
        r.regions.push_back(c);
    }
}

// A failing verdict's reason in words: which value, where, and how many of its kind.
std::string reason_of(const CheckVerdict& v, const ValueFaults& faults, const Model& model)
{
    const CheckPoint& at = *v.at;
    if (v.kind == "error")
        return "largest error " + exact_number(v.error) + " (pi Lr/(rho E0)) at " + describe(at) +
               ": the shader's value " + exact_number(at.value) + ", " + model.name() + "'s " +
               exact_number(at.reference);
    if (v.kind == "negative")
        return "a negative value, " + exact_number(at.value) + ", at " + describe(at) + "; " +
               std::to_string(faults.negative) + " negative in all, this the lowest";
    const size_t count = v.kind == "nan" ? faults.nan : faults.inf;
    return exact_number(at.value) + " at " + describe(at) + "; " + std::to_string(count) + " " +
           (v.kind == "nan" ? "NaN" : "Inf") + " in all, this the first";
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

CheckPoint point_at(const Angles& a, double value, const std::string& where)
{
    const double deg = 180 / M_PI;
    return {where, a.theta_i * deg, a.theta_r * deg, a.phi * deg, a.sigma, a.rho, value};
}

CheckPoint point_at(const glm::dvec3& l, const glm::dvec3& v, double sigma, double rho,
                    double value, const std::string& where)
{
    // The directions as given (a few ULP long, below the horizon): theta from n = +z, phi the
    // view's azimuth from the light's (the light in the xz-plane in eval's convention).
    const double deg = 180 / M_PI;
    const auto theta = [](const glm::dvec3& d) {
        return std::acos(std::clamp(d.z / glm::length(d), -1.0, 1.0));
    };
    double phi = std::fmod((std::atan2(v.y, v.x) - std::atan2(l.y, l.x)) * deg, 360.0);
    phi = phi < 0 ? phi + 360 : phi + 0.0; // + 0: no "-0"
    if (phi >= 360)
        phi = 0; // a tiny negative angle rounded up
    return {where, theta(l) * deg, theta(v) * deg, phi, sigma, rho, value};
}

void ValueFaults::add(const ValueFaults& later)
{
    nan += later.nan, inf += later.inf, negative += later.negative;
    if (!nan_at)
        nan_at = later.nan_at;
    if (!inf_at)
        inf_at = later.inf_at;
    if (later.negative_at && !(negative_at && negative_at->value <= later.negative_at->value))
        negative_at = later.negative_at;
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
                        a.faults.add(u[j], [&] {
                            return point_at(points[j].l, points[j].v, s, 1.0, u[j],
                                            "the white furnace");
                        });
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
        r.faults.add(a.faults);
        if (std::isfinite(r.albedo_max) && !(a.max <= r.albedo_max))
            r.albedo_max = a.max;
    }
    return r;
}

CheckVerdict check_verdict(const CheckReport& r, const Model& model, double tolerance,
                           bool beyond_domain)
{
    const ModelError* e = r.find(model);
    if (!e)
        throw UsageError("--against '" + model.name() + "': not a model check compares with (" +
                         join_names(check_candidates()) + ")");
    CheckVerdict v;
    v.tolerance = tolerance;
    v.beyond_domain = beyond_domain;
    ValueFaults faults = r.faults; // within the domain first: the first NaN is one of those
    if (beyond_domain)
        faults.add(r.beyond_faults);
    const CheckPoint* worst = &e->max_at;
    v.error = e->max;
    if (e->region_max > v.error)
        v.error = e->region_max, worst = &e->region_max_at;
    if (beyond_domain && e->beyond_max > v.error)
        v.error = e->beyond_max, worst = &e->beyond_max_at;
    if (faults.nan_at)
        v.kind = "nan", v.at = faults.nan_at;
    else if (faults.inf_at)
        v.kind = "inf", v.at = faults.inf_at;
    else if (faults.negative_at)
        v.kind = "negative", v.at = faults.negative_at;
    else if (!(v.error <= tolerance))
        v.kind = "error", v.at = *worst;
    v.pass = v.kind.empty();
    if (!v.pass)
        v.reason = reason_of(v, faults, model);
    return v;
}

bool check_passes(const CheckReport& r, const Model& model, double tolerance, bool beyond_domain)
{
    return check_verdict(r, model, tolerance, beyond_domain).pass;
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
