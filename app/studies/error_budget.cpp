// Measuring and applying the error budget.
#include "studies/error_budget.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>

#include <glm/geometric.hpp>

#include <nlohmann/json.hpp>

#include "base/errors.h"
#include "base/files.h"
#include "base/format.h"
#include "base/numbers.h"
#include "base/stats.h"
#include "brdf/angle_grid.h"
#include "platform/headless.h"
#include "render/eval_gl.h"
#include "studies/bench.h"

namespace fs = std::filesystem;

namespace onlab {

namespace {

// The direction d in a frame whose z axis is n (the models are isotropic: any tangent will do).
glm::dvec3 local(const glm::dvec3& n, const glm::dvec3& d)
{
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 t = glm::normalize(glm::cross(helper, n)), b = glm::cross(n, t);
    return {glm::dot(d, t), glm::dot(d, b), glm::dot(d, n)};
}

size_t bracket(const std::vector<double>& grid, double x)
{
    const auto it = std::upper_bound(grid.begin(), grid.end(), x);
    return it == grid.begin() ? 0 : size_t(it - grid.begin()) - 1;
}

} // namespace

double ErrorTable::error_at(const Entry& e, double sigma, double theta) const
{
    const size_t s0 = bracket(sigmas, sigma), t0 = bracket(light_thetas, theta);
    const size_t s1 = std::min(s0 + 1, sigmas.size() - 1),
                 t1 = std::min(t0 + 1, light_thetas.size() - 1);
    const size_t n = light_thetas.size();
    return std::max(
        {e.error[s0 * n + t0], e.error[s0 * n + t1], e.error[s1 * n + t0], e.error[s1 * n + t1]});
}

ErrorTable measure_error_table(const platform::HeadlessContext& context,
                               const ShaderLibrary& library, int frames)
{
    ErrorTable table;
    for (int s = 0; s <= 32; ++s)
        table.sigmas.push_back(0.05 * s);
    for (double s : {2.0, 3.0, 10.0})
        table.sigmas.push_back(s);
    for (int t = 0; t <= 180; t += 10)
        table.light_thetas.push_back(t);

    BenchOptions o;
    o.width = 640;
    o.height = 360;
    o.frames = frames;
    // The 1994 models and their ports: the budget is the error against on-full, which Fujii's
    // and the EON models do not approximate (they differ from it by design, see docs/truth.md).
    for (const Model& m : all_models())
        if (m.id != ModelId::fujii && m.id != ModelId::eon && m.id != ModelId::eon_approx)
            o.models.push_back(m);
    o.timing_only = true; // the errors are measured below, per sigma and light
    const BenchReport costs = run_bench(context, library, o);
    table.renderer = costs.renderer;

    std::vector<Model> models;
    for (const BenchRow& row : costs.rows)
        if (row.model.id != ModelId::unlit)
            models.push_back(row.model);
    const std::vector<glm::dvec3> normals = disc_normals(24);
    std::vector<EvalPoint> points;
    std::vector<double> reference;
    for (double sigma : table.sigmas)
        for (double theta : table.light_thetas) {
            const double t = theta * kPi / 180;
            const glm::dvec3 light(std::sin(t), 0, std::cos(t)), view(0, 0, 1);
            for (const glm::dvec3& n : normals) {
                points.push_back({local(n, light), local(n, view), sigma, 1.0});
                reference.push_back(evaluate(Model{ModelId::on_full}, {0, 0, 1}, points.back().l,
                                             points.back().v, sigma, 1.0));
            }
        }
    const auto values = GlEvaluator(library, models).evaluate(points);
    const size_t cells = table.sigmas.size() * table.light_thetas.size();
    for (size_t m = 0; m < models.size(); ++m) {
        ErrorTable::Entry entry{models[m], 0, std::vector<double>(cells, 0.0)};
        for (const BenchRow& row : costs.rows)
            if (row.model == models[m])
                entry.cost_ms = row.ms_median;
        for (size_t c = 0; c < cells; ++c) {
            ErrorAccumulator cell; // a non-finite value is an infinite error: it shows in the max
            for (size_t k = 0; k < normals.size(); ++k) {
                const size_t i = c * normals.size() + k;
                const double v = values[m][i];
                cell.add(std::isfinite(v) ? std::abs(v - reference[i]) * kPi : INFINITY, k);
            }
            entry.error[c] = cell.max;
        }
        if (models[m].id == ModelId::on_full && !models[m].lut)
            std::fill(entry.error.begin(), entry.error.end(), 0.0); // the reference itself
        table.models.push_back(entry);
    }
    std::sort(table.models.begin(), table.models.end(),
              [](const auto& a, const auto& b) { return a.cost_ms < b.cost_ms; });
    return table;
}

std::string error_table_json(const ErrorTable& t)
{
    using json = nlohmann::ordered_json;
    json models = json::array();
    for (const auto& e : t.models)
        models.push_back({{"name", e.model.name()}, {"cost_ms", e.cost_ms}, {"error", e.error}});
    return json{{"what", "max over a sphere's visible surface of |model - on-full| in pi Lr/(rho "
                         "E0), rho = 1, through the GLSL; error[s * len(light_thetas) + t]; "
                         "regenerated by onlab bench --error-table"},
                {"renderer", t.renderer},
                {"sigmas", t.sigmas},
                {"light_thetas", t.light_thetas},
                {"models", models}}
               .dump(1) +
           "\n";
}

ErrorTable load_error_table(const fs::path& file)
{
    std::ifstream in(file);
    if (!in)
        throw UsageError("cannot read the error table '" + file.string() +
                         "' (make it with onlab bench --error-table)");
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        ErrorTable t;
        t.renderer = j.at("renderer").get<std::string>();
        t.sigmas = j.at("sigmas").get<std::vector<double>>();
        t.light_thetas = j.at("light_thetas").get<std::vector<double>>();
        for (const auto& m : j.at("models")) {
            ErrorTable::Entry e{parse_model(m.at("name").get<std::string>()),
                                m.at("cost_ms").get<double>(),
                                m.at("error").get<std::vector<double>>()};
            if (e.error.size() != t.sigmas.size() * t.light_thetas.size())
                throw UsageError("the error list of " + e.model.name() + " has the wrong size");
            t.models.push_back(e);
        }
        if (t.sigmas.empty() || t.light_thetas.empty() || t.models.empty())
            throw UsageError("empty");
        // error_at brackets by binary search, which needs both grids ascending.
        for (const auto* grid : {&t.sigmas, &t.light_thetas})
            if (std::adjacent_find(grid->begin(), grid->end(), std::greater_equal<double>()) !=
                grid->end())
                throw UsageError(std::string(grid == &t.sigmas ? "sigmas" : "light_thetas") +
                                 " not strictly ascending");
        // apply_error_budget takes the first that qualifies: cheapest first, whatever the order
        // in the file.
        std::stable_sort(t.models.begin(), t.models.end(),
                         [](const auto& a, const auto& b) { return a.cost_ms < b.cost_ms; });
        return t;
    } catch (const std::exception& e) {
        throw UsageError(file.string() + ": not an error table: " + e.what());
    }
}

fs::path default_error_table()
{
    return installed_or_source("data/error-budget.json", ONLAB_SOURCE_ERROR_TABLE);
}

void apply_error_budget(GridScene& scene, const ErrorTable& table, double max_error,
                        const std::string& table_name)
{
    // The angle between light and view, in view space (an orbiting camera changes it).
    const double theta =
        std::acos(std::clamp(grid_light_direction(scene).z, -1.0, 1.0)) * 180 / kPi;
    struct Choice {
        Model model;
        std::string why;
    };
    const auto choose = [&](double sigma) {
        for (const ErrorTable::Entry& e : table.models) {
            const double err =
                e.model == Model{ModelId::on_full} ? 0.0 : table.error_at(e, sigma, theta);
            if (err <= max_error)
                return Choice{e.model,
                              format_text("error budget %.3g: the cheapest model within it "
                                          "(measured max error %.3g at sigma %.3g, light %.0f "
                                          "deg; %.2f ms; %s)",
                                          max_error, err, sigma, theta, e.cost_ms,
                                          table_name.c_str())};
        }
        return Choice{Model{ModelId::on_full},
                      format_text("error budget %.3g: nothing cheaper qualifies", max_error)};
    };
    if (scene.grid)
        for (int r = 0; r < int(scene.rows.size()); ++r)
            for (int c = 0; c < int(scene.sigmas.size()); ++c) {
                const Choice choice = choose(scene.sigmas[c]);
                scene.cell_models[{r, c}] = {choice.model, choice.why};
            }
    for (FreeSphere& s : scene.spheres) {
        const Choice choice = choose(s.sigma);
        s.model = choice.model;
        s.why = choice.why;
    }
}

} // namespace onlab
