// The grid's layout in pixels, the materials of its cells, and its labels.
#include "scene/layout.h"

#include <algorithm>
#include <cmath>

#include "base/format.h"

namespace onlab {

glm::dvec2 label_bands(int width, int height)
{
    return {std::clamp(0.14 * width, 60.0, 200.0), std::clamp(0.06 * height, 18.0, 48.0)};
}

std::vector<SphereDraw> scene_draws(const GridScene& scene, const Frame& frame, bool with_why)
{
    const bool has_grid = scene.grid && !scene.rows.empty() && !scene.sigmas.empty();
    return scene_draws(scene, frame,
                       has_grid ? layout_grid(scene, frame) : std::vector<SpherePlacement>{},
                       with_why);
}

std::vector<SphereDraw> scene_draws(const GridScene& scene, const Frame& frame,
                                    const std::vector<SpherePlacement>& grid, bool with_why)
{
    const int width = frame.width, height = frame.height;
    std::vector<SphereDraw> draws;
    draws.reserve(grid.size() + scene.spheres.size());
    for (const SpherePlacement& s : grid) {
        Model model = scene.rows[s.row];
        std::string why;
        const auto cell = scene.cell_models.find({s.row, s.column});
        if (cell != scene.cell_models.end()) {
            model = cell->second.model;
            if (with_why)
                why = cell->second.why;
        } else if (with_why) {
            why = scene.rows_origin + " row " + std::to_string(s.row) + ", sigma column " +
                  std::to_string(s.column);
        }
        draws.push_back({s.center_px, s.radius_px, model, scene.sigmas[s.column], scene.rho,
                         scene.shows_difference(s.row), why});
    }
    for (const FreeSphere& f : scene.spheres)
        draws.push_back({{f.center.x * width, (1.0 - f.center.y) * height},
                         f.radius * height,
                         f.model,
                         f.sigma,
                         f.rho,
                         false,
                         with_why ? f.why : std::string()});
    return draws;
}

namespace {

// The band the window's panels keep, in whole pixels, as the grid leaves it.
int inset_px(const Frame& frame)
{
    return static_cast<int>(std::min(frame.left_inset_px, 0.6 * frame.width));
}

} // namespace

std::vector<SpherePlacement> layout_cells(const GridCells& cells)
{
    std::vector<SpherePlacement> out;
    for (int r = 0; r < cells.rows; ++r)
        for (int c = 0; c < cells.columns; ++c)
            out.push_back(
                {cells.origin_px + glm::dvec2(c + 0.5, cells.rows - r - 0.5) * cells.cell_px,
                 cells.radius_px(), r, c});
    return out;
}

GridCells grid_cells(const GridScene& scene, const Frame& frame)
{
    const int inset = inset_px(frame);
    GridCells cells =
        grid_cells(static_cast<int>(scene.rows.size()), static_cast<int>(scene.sigmas.size()),
                   frame.width - inset, frame.height, scene.labels);
    cells.origin_px.x += inset;
    return cells;
}

GridCells grid_cells(int rows, int columns, int width, int height, bool labels)
{
    const glm::dvec2 band = labels ? label_bands(width, height) : glm::dvec2(0, 0);
    // The top band holds the columns' roughness, the bottom one (as high) the caption.
    const double w = width - band.x, h = height - 2 * band.y;
    const double cell = std::min(w / columns, h / rows);
    return {{band.x + 0.5 * (w - cell * columns), band.y + 0.5 * (h - cell * rows)},
            cell,
            rows,
            columns};
}

std::vector<SpherePlacement> layout_grid(const GridScene& scene, const Frame& frame)
{
    return layout_cells(grid_cells(scene, frame));
}

std::vector<SpherePlacement> layout_grid(int rows, int columns, int width, int height, bool labels)
{
    return layout_cells(grid_cells(rows, columns, width, height, labels));
}

std::vector<Label> grid_labels(const GridScene& scene, const Frame& frame)
{
    const int width = frame.width, height = frame.height;
    std::vector<Label> labels;
    if (!scene.grid)
        return labels;
    const std::vector<SpherePlacement> spheres = layout_grid(scene, frame);
    const glm::dvec2 band = label_bands(width, height);
    for (const SpherePlacement& s : spheres) {
        const double top = height - s.center_px.y; // from the top
        if (s.row == 0)
            labels.push_back({format_text("sigma = %.2f rad", scene.sigmas[s.column]),
                              s.center_px.x, 0.5 * band.y, true});
        if (s.column == 0) {
            std::string name = scene.rows[s.row].name();
            if (scene.shows_difference(s.row))
                name = "|" + name + " - " + scene.difference_reference.name() + "|";
            labels.push_back({name, std::min(frame.left_inset_px, 0.6 * width) + 6.0, top, false});
        }
    }
    return labels;
}

} // namespace onlab
