// The dense-grid comparison of models against a reference (onlab compare).
#include "studies/compare.h"

#include <cmath>

#include "brdf/error_units.h"
#include "render/eval_gl.h"

namespace onlab {

namespace {

const glm::dvec3 kNormal(0, 0, 1); // eval's convention: n = +z

CompareReport measure(const std::vector<Angles>& grid, const std::vector<EvalPoint>& points,
                      const std::vector<Model>& models, const Model& reference,
                      const std::vector<std::vector<double>>& values)
{
    std::vector<double> ref(grid.size());
    for (size_t k = 0; k < grid.size(); ++k)
        ref[k] = evaluate(reference, kNormal, points[k].l, points[k].v, grid[k].sigma, grid[k].rho);
    CompareReport report{reference, grid.size(), {}};
    for (size_t m = 0; m < models.size(); ++m) {
        ModelComparison c{models[m], {}, {}, {}};
        for (size_t k = 0; k < grid.size(); ++k) {
            // A NaN is what ErrorAccumulator counts apart; an infinite value is no error either.
            const double v = values[m][k];
            const double e = std::isfinite(v) ? error_units(v, ref[k], grid[k].rho) : NAN;
            c.all.add(e, k);
            if (!near_grazing(grid[k]))
                c.away.add(e, k);
        }
        if (c.all.count > 0)
            c.worst = grid[c.all.worst];
        report.models.push_back(c);
    }
    return report;
}

} // namespace

CompareReport compare_values(const std::vector<Model>& models, const Model& reference,
                             const std::vector<std::vector<double>>& values)
{
    const std::vector<Angles> grid = dense_angle_grid();
    return measure(grid, eval_points(grid), models, reference, values);
}

CompareReport compare_cpu(const std::vector<Model>& models, const Model& reference)
{
    const std::vector<Angles> grid = dense_angle_grid();
    const std::vector<EvalPoint> points = eval_points(grid);
    std::vector<std::vector<double>> values(models.size(), std::vector<double>(grid.size()));
    for (size_t m = 0; m < models.size(); ++m)
        for (size_t k = 0; k < grid.size(); ++k)
            values[m][k] =
                evaluate(models[m], kNormal, points[k].l, points[k].v, grid[k].sigma, grid[k].rho);
    return measure(grid, points, models, reference, values);
}

// The context is unused but for its promise: a current GL context on this thread.
CompareReport compare_gl(const platform::HeadlessContext&, const ShaderLibrary& library,
                         const std::vector<Model>& models, const Model& reference,
                         const EvalOptions& options)
{
    const std::vector<Angles> grid = dense_angle_grid();
    const std::vector<EvalPoint> points = eval_points(grid);
    const std::vector<std::vector<float>> gl_values =
        GlEvaluator(library, models, options).evaluate(points);
    std::vector<std::vector<double>> values(models.size());
    for (size_t m = 0; m < models.size(); ++m)
        values[m].assign(gl_values[m].begin(), gl_values[m].end());
    return measure(grid, points, models, reference, values);
}

} // namespace onlab
