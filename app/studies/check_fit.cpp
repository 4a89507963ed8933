// onlab check's model fit: each built-in model's error against the shader as it is, then after
// the best constant scale and the best sigma per sigma of the sweep; the closest model is the one
// that fits best after both, so that a shader with a scale or roughness mistake is still named
// after the model it was meant to be.
#include <algorithm>
#include <cmath>

#include "base/numbers.h"
#include "brdf/angle_grid.h"
#include "brdf/error_units.h"
#include "studies/check.h"

namespace onlab {

namespace {

const glm::dvec3 kNormal(0, 0, 1);
constexpr double kMaxMappedSigma = 5.0; // the search's top: sigma^2 at pi/2 is 2.47

// The grid's points as the fits use them: index, sigma's place in the sweep, grazing or not.
struct GridView {
    std::vector<Angles> grid;
    std::vector<EvalPoint> points;
    std::vector<size_t> sigma_index;
    std::vector<std::vector<size_t>> fit_points; // per sigma: the mapping's subset, off grazing
    std::vector<std::vector<size_t>> away;       // per sigma: every point off grazing
};

bool on_step(double radians, int step_deg, int max_deg)
{
    const double deg = radians * 180 / kPi, whole = std::round(deg);
    return std::abs(deg - whole) < 1e-9 && int(whole) % step_deg == 0 && whole <= max_deg;
}

GridView grid_view(const std::vector<double>& sigmas)
{
    GridView g{dense_angle_grid(), {}, {}, {}, {}};
    g.points = eval_points(g.grid);
    g.fit_points.resize(sigmas.size());
    g.away.resize(sigmas.size());
    for (size_t k = 0; k < g.grid.size(); ++k) {
        const Angles& a = g.grid[k];
        const size_t s = size_t(std::find(sigmas.begin(), sigmas.end(), a.sigma) - sigmas.begin());
        g.sigma_index.push_back(s);
        if (near_grazing(a))
            continue;
        g.away[s].push_back(k);
        // 10-degree steps of both thetas, phi over [0, 180] in 30: 1134 points a sigma, enough
        // to tell the models' shapes apart, few enough for a search per model and sigma.
        if (on_step(a.theta_i, 10, 80) && on_step(a.theta_r, 10, 80) && on_step(a.phi, 30, 180))
            g.fit_points[s].push_back(k);
    }
    return g;
}

double model_at(const Model& m, const GridView& g, size_t k, double sigma)
{
    return evaluate(m, kNormal, g.points[k].l, g.points[k].v, sigma, g.grid[k].rho);
}

// The squared error of model m at sigma_m against the shader's values over `subset`, with the
// shader's values scaled by the least-squares factor (in the report's units, pi / rho). Summed
// from the residuals, not as sum m^2 - (sum u m)^2 / sum u^2, which cancels to noise (even below
// 0) where the fit is exact.
double scaled_sse(const Model& m, const GridView& g, const std::vector<size_t>& subset,
                  const std::vector<double>& u, double sigma_m)
{
    std::vector<std::pair<size_t, double>> values;
    values.reserve(subset.size());
    double uu = 0, um = 0;
    for (size_t k : subset) {
        if (!std::isfinite(u[k]))
            continue;
        const double w = std::pow(kPi / g.grid[k].rho, 2), mk = model_at(m, g, k, sigma_m);
        uu += w * u[k] * u[k];
        um += w * u[k] * mk;
        values.push_back({k, mk});
    }
    const double s = uu > 0 ? um / uu : 1;
    double sse = 0;
    for (const auto& [k, mk] : values)
        sse += std::pow(kPi / g.grid[k].rho * (s * u[k] - mk), 2);
    return sse;
}

// The sigma of model m that fits the shader best at one sigma of the sweep: a scan on a square-
// root scale (fine near 0, where the models change as sigma^2), then golden section about the best.
double best_sigma(const Model& m, const GridView& g, const std::vector<size_t>& subset,
                  const std::vector<double>& u, double sigma)
{
    const int n = 48;
    const auto at = [&](int j) { return kMaxMappedSigma * double(j * j) / (n * n); };
    int best = 0;
    double best_e = scaled_sse(m, g, subset, u, 0);
    for (int j = 1; j <= n; ++j) {
        const double e = scaled_sse(m, g, subset, u, at(j));
        if (e < best_e * (1 - 1e-12)) { // the first of equals: sigma 0 for a flat model
            best = j;
            best_e = e;
        }
    }
    double a = at(std::max(0, best - 1)), b = at(std::min(n, best + 1));
    const double r = (std::sqrt(5.0) - 1) / 2;
    double c = b - r * (b - a), d = a + r * (b - a);
    double ec = scaled_sse(m, g, subset, u, c), ed = scaled_sse(m, g, subset, u, d);
    for (int it = 0; it < 40; ++it) {
        if (ec <= ed) {
            b = d, d = c, ed = ec;
            c = b - r * (b - a), ec = scaled_sse(m, g, subset, u, c);
        } else {
            a = c, c = d, ec = ed;
            d = a + r * (b - a), ed = scaled_sse(m, g, subset, u, d);
        }
    }
    // The sweep's own sigma competes too: a shader without a mapping mistake maps to it exactly.
    double found = 0.5 * (a + b), found_e = scaled_sse(m, g, subset, u, found);
    if (found_e >= best_e)
        found = at(best), found_e = best_e;
    return scaled_sse(m, g, subset, u, sigma) <= found_e ? sigma : found;
}

// The raw errors of model m (as the shader is), overall and per sigma.
void raw_errors(ModelError& e, const GridView& g, const std::vector<double>& u, size_t sigmas)
{
    std::vector<double> max(sigmas, 0), sum(sigmas, 0), count(sigmas, 0);
    double all_sum = 0, all_count = 0;
    for (size_t k = 0; k < g.grid.size(); ++k) {
        if (!std::isfinite(u[k]))
            continue;
        const double ref = model_at(e.model, g, k, g.grid[k].sigma);
        const double err = error_units(u[k], ref, g.grid[k].rho);
        if (near_grazing(g.grid[k])) {
            e.max_grazing = std::max(e.max_grazing, err);
            continue;
        }
        const size_t s = g.sigma_index[k];
        max[s] = std::max(max[s], err);
        sum[s] += err * err;
        count[s] += 1;
        if (err > e.max) { // a failing verdict names the point
            e.max = err;
            e.max_at = point_at(g.grid[k], u[k], "the dense grid");
            e.max_at.reference = ref;
        }
        all_sum += err * err;
        all_count += 1;
    }
    e.max_grazing = std::max(e.max_grazing, e.max);
    e.rms = all_count ? std::sqrt(all_sum / all_count) : 0;
    e.sigma_max = max;
    for (size_t s = 0; s < sigmas; ++s)
        e.sigma_rms.push_back(count[s] ? std::sqrt(sum[s] / count[s]) : 0);
}

struct Corrected {
    double scale = 1, rms = 0, max = 0;
};

// The one scale over every sigma with the model at `mapped` sigmas, and the error left.
Corrected apply_mapping(const Model& model, const GridView& g, const std::vector<double>& u,
                        const std::vector<double>& mapped_sigmas)
{
    std::vector<std::pair<size_t, double>> mapped; // (grid index, the model there)
    mapped.reserve(u.size());
    double uu = 0, um = 0;
    for (size_t s = 0; s < g.away.size(); ++s)
        for (size_t k : g.away[s]) {
            if (!std::isfinite(u[k]))
                continue;
            const double m = model_at(model, g, k, mapped_sigmas[s]);
            const double w = std::pow(kPi / g.grid[k].rho, 2);
            uu += w * u[k] * u[k];
            um += w * u[k] * m;
            mapped.push_back({k, m});
        }
    Corrected c;
    c.scale = uu > 0 ? um / uu : 1;
    double sum = 0;
    for (const auto& [k, m] : mapped) {
        const double err = error_units(c.scale * u[k], m, g.grid[k].rho);
        c.max = std::max(c.max, err);
        sum += err * err;
    }
    c.rms = mapped.empty() ? 0 : std::sqrt(sum / double(mapped.size()));
    return c;
}

// The best sigmas (each fitted with a scale of its own), then the one scale over them all. The
// sweep's own sigmas with their one scale compete, so that the correction never fits worse
// than the scale alone (a flaw the per-sigma scales hide can make the mapping a worse fit).
void corrected_errors(ModelError& e, const GridView& g, const std::vector<double>& u,
                      const std::vector<double>& sigmas)
{
    for (size_t s = 0; s < g.fit_points.size(); ++s)
        e.best_sigmas.push_back(best_sigma(e.model, g, g.fit_points[s], u, sigmas[s]));
    Corrected c = apply_mapping(e.model, g, u, e.best_sigmas);
    if (e.best_sigmas != sigmas) {
        const Corrected identity = apply_mapping(e.model, g, u, sigmas);
        if (identity.rms <= c.rms) {
            c = identity;
            e.best_sigmas = sigmas;
        }
    }
    e.scale = c.scale, e.corrected_rms = c.rms, e.corrected_max = c.max;
}

// sigma' = c sigma^p by least squares in log space, over the sweep's sigmas above 0 whose best
// sigma is neither ~0 (no roughness to map) nor at the search's top.
void fit_law(CheckReport& r)
{
    const ModelError& e = r.closest_model();
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    size_t n = 0;
    for (size_t s = 0; s < r.sigmas.size(); ++s) {
        const double x = r.sigmas[s], y = e.best_sigmas[s];
        if (x <= 0 || y < 1e-3 || y > 0.999 * kMaxMappedSigma)
            continue;
        sx += std::log(x), sy += std::log(y);
        sxx += std::log(x) * std::log(x), sxy += std::log(x) * std::log(y);
        ++n;
    }
    r.law_points = n;
    if (n < 2)
        return; // c = p = 1 stand: nothing to fit (a model without roughness)
    r.law_p = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    r.law_c = std::exp((sy - r.law_p * sx) / n);
}

} // namespace

void fit_models(CheckReport& r, const std::vector<double>& u)
{
    const GridView g = grid_view(r.sigmas);
    r.against.clear();
    for (const Model& m : check_candidates()) {
        ModelError e;
        e.model = m;
        raw_errors(e, g, u, r.sigmas.size());
        corrected_errors(e, g, u, r.sigmas);
        r.against.push_back(e);
    }
    // The least error after the corrections; of those within 1e-5 of it (a Lambert shader fits
    // every model at sigma' = 0), the least error as it is.
    double best = r.against.front().corrected_rms;
    for (const ModelError& e : r.against)
        best = std::min(best, e.corrected_rms);
    r.closest = 0;
    double closest_raw = INFINITY;
    for (size_t i = 0; i < r.against.size(); ++i)
        if (r.against[i].corrected_rms <= best + 1e-5 && r.against[i].rms < closest_raw) {
            r.closest = i;
            closest_raw = r.against[i].rms;
        }
    fit_law(r);
}

} // namespace onlab
