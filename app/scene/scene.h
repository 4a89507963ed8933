// The scene model: a grid of spheres (columns = roughness, rows = models), the light, the camera,
// free spheres and the difference view. Its layout in pixels is scene/layout.h.
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "base/parse.h"
#include "brdf/models.h"
#include "brdf/roughness_units.h"

namespace onlab {

// A sphere placed freely by a scene file: centre in [0, 1]^2 of the image (x right, y down),
// radius as a fraction of the image height.
struct FreeSphere {
    glm::dvec2 center;
    double radius;
    Model model;
    double sigma;
    glm::dvec3 rho;
    std::string why; // where its material came from, for --report
};

// A cell of the grid: row (a model, from the top) and column (a sigma).
struct GridCell {
    int row, column;
    bool operator<(const GridCell& o) const
    {
        return std::tie(row, column) < std::tie(o.row, o.column);
    }
};

// A cell's own model, in place of its row's, and why (for --report).
struct CellModel {
    Model model;
    std::string why;
};

struct GridScene {
    std::vector<Model> rows{parse_model_list("lambert,on-full,on-simple,on-simple+lut")};
    std::vector<double> sigmas{0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
    double light_theta_deg = 45.0; // from the view axis
    double light_phi_deg = 135.0;  // about it, counter-clockwise from screen right: upper left
    glm::dvec3 rho{0.8, 0.8, 0.8}; // albedo per channel
    int lut_size = kDefaultLutSize;
    bool labels = false; // leave room for the row and column labels and the caption
    // The unit the columns' roughness is shown in (the sigmas are radians whatever it says).
    RoughnessUnit roughness_unit = RoughnessUnit::sigma_rad;
    // Said first in the caption, before the light: a sweep's frame and its swept value.
    std::string caption;
    // The difference view: rows listed here show |model - reference| as a heat map instead.
    std::vector<int> difference_rows;
    Model difference_reference{ModelId::on_full};
    double difference_scale = 0.1; // the heat map's top, in pi Lr/(rho E0)
    // An orbit camera: the light's direction is given in the world, and the camera turned by
    // these angles about the grid; every sphere is round, so only the light moves in view space.
    double camera_yaw_deg = 0, camera_pitch_deg = 0;
    bool grid = true;                             // a scene file may have free spheres only
    std::vector<FreeSphere> spheres;              // drawn after the grid
    std::string rows_origin = "the default rows"; // for --report: where the rows came from
    // The error budget's choice per grid cell (row, column), replacing the row's model there.
    std::map<GridCell, CellModel> cell_models;
    // The user models' @param values (--param, the window's sliders); a parameter not here takes
    // the default its annotation declares.
    UserParams user_params;

    bool shows_difference(int row) const;
};

// Towards the light, in the camera frame (x right, y up, z towards the viewer).
glm::dvec3 grid_light_direction(const GridScene& scene);

} // namespace onlab
