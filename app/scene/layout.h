// The scene laid out in pixels: where each sphere goes, with which material, and the labels.
#pragma once

#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace onlab {

// The image the scene is laid out in. The grid keeps clear of a band of left_inset_px on the left
// (the window's control panels; at most 60% of the width).
struct Frame {
    int width, height;
    double left_inset_px = 0;
};

// One sphere to draw, with its material resolved.
struct SphereDraw {
    glm::dvec2 center_px; // from the bottom-left corner
    double radius_px;
    Model model;
    double sigma;
    glm::dvec3 rho;
    bool difference;
    std::string why; // empty unless asked for
};

struct SpherePlacement {
    glm::dvec2 center_px; // from the bottom-left corner of the image
    double radius_px;
    int row, column;
};

// The grid's cells, then the free spheres; `why` filled only `with_why` (reports: it is text built
// per sphere, which the per-frame path does not need). The second form takes the grid's
// placements already laid out (none where the scene draws no grid).
std::vector<SphereDraw> scene_draws(const GridScene& scene, const Frame& frame,
                                    bool with_why = false);
std::vector<SphereDraw> scene_draws(const GridScene& scene, const Frame& frame,
                                    const std::vector<SpherePlacement>& grid, bool with_why);

// The grid's equal square cells, rows counted from the top: row r's cells lie in
// [origin.y + (rows - 1 - r) cell, origin.y + (rows - r) cell), in pixels from the bottom-left
// corner of the image, and column c's in [origin.x + c cell, origin.x + (c + 1) cell).
struct GridCells {
    glm::dvec2 origin_px; // the bottom-left corner of the bottom row's first cell
    double cell_px;
    int rows, columns;
    double radius_px() const { return 0.44 * cell_px; } // each cell's sphere's
};
GridCells grid_cells(int rows, int columns, int width, int height, bool labels = false);
GridCells grid_cells(const GridScene& scene, const Frame& frame);

// Equal cells that fill the image, spheres centred in them with a margin between; with labels,
// a band on the left (model names), at the top (sigma) and at the bottom (the caption: the light)
// is kept free.
std::vector<SpherePlacement> layout_grid(int rows, int columns, int width, int height,
                                         bool labels = false);
std::vector<SpherePlacement> layout_grid(const GridScene& scene, const Frame& frame);
// A sphere centred in each of the cells, row by row from the top.
std::vector<SpherePlacement> layout_cells(const GridCells& cells);

// The label bands: left band width and top band height in pixels.
glm::dvec2 label_bands(int width, int height);

// The grid's labels: sigma (with its unit) above each column, the model's name beside each row
// (a difference row's names its reference too). Positions in pixels from the top-left corner;
// `x` is the text's left edge for row labels and its centre for column labels.
struct Label {
    std::string text;
    double x, y;
    bool centred;
};
std::vector<Label> grid_labels(const GridScene& scene, const Frame& frame);

} // namespace onlab
