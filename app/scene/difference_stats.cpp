// The difference rows' figures on the double reference.
#include "scene/difference_stats.h"

#include <vector>

#include "base/stats.h"
#include "brdf/angle_grid.h"
#include "brdf/error_units.h"
#include "brdf/models.h"

namespace onlab {

DifferenceStats difference_stats(const GridScene& scene, int row)
{
    const glm::dvec3 light = grid_light_direction(scene), view(0, 0, 1);
    const double rho = scene.rho.y; // the shader's difference is the green channel's
    const std::vector<glm::dvec3> normals = disc_normals(40);
    ErrorAccumulator e;
    for (size_t column = 0; column < scene.sigmas.size(); ++column) {
        const auto cell = scene.cell_models.find({row, int(column)});
        const Model model = cell != scene.cell_models.end() ? cell->second.model : scene.rows[row];
        const double sigma = scene.sigmas[column];
        for (const glm::dvec3& normal : normals) {
            const double a = evaluate(model, normal, light, view, sigma, rho);
            const double b = evaluate(scene.difference_reference, normal, light, view, sigma, rho);
            e.add(error_units(a, b, rho));
        }
    }
    return {e.max, e.rms()};
}

} // namespace onlab
