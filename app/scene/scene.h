// The default scene: a grid of spheres, columns = roughness, rows = models, framed to the image.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "brdf/models.h"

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

struct GridScene {
    std::vector<Model> rows{parse_model_list("lambert,on-full,on-simple,on-simple+lut")};
    std::vector<double> sigmas{0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
    double light_theta_deg = 45.0; // from the view axis
    double light_phi_deg = 135.0;  // about it, counter-clockwise from screen right: upper left
    glm::dvec3 rho{0.8, 0.8, 0.8}; // albedo per channel
    int lut_size = 512;
    bool labels = false;      // leave room for the row and column labels
    double left_inset_px = 0; // keep this band free on the left (the window's control panels)
    // The difference view: rows listed here show |model - reference| as a heat map instead.
    std::vector<int> difference_rows;
    Model difference_reference{ModelId::on_full};
    double difference_scale = 0.1; // the heat map's top, in pi Lr/(rho E0)
    // An orbit camera: the light's direction is given in the world, and the camera turned by
    // these angles about the grid; every sphere is round, so only the light moves in view space.
    double camera_yaw_deg = 0, camera_pitch_deg = 0;
    bool grid = true;                    // a scene file may have free spheres only
    std::vector<FreeSphere> spheres;     // drawn after the grid
    std::string row_source = "--models"; // for --report: where the rows came from
    // The error budget's choice per grid cell (row, column), replacing the row's model there.
    std::map<std::pair<int, int>, std::pair<Model, std::string>> cell_models;

    bool shows_difference(int row) const;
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

// The grid's cells, then the free spheres; `why` filled only `with_why` (reports: it is text built
// per sphere, which the per-frame path does not need).
std::vector<SphereDraw> scene_draws(const GridScene& scene, int width, int height,
                                    bool with_why = false);

// Towards the light, in the camera frame (x right, y up, z towards the viewer).
glm::dvec3 grid_light_direction(const GridScene& scene);

struct SpherePlacement {
    glm::dvec2 center_px; // from the bottom-left corner of the image
    double radius_px;
    int row, column;
};

// Equal cells that fill the image, spheres centred in them with a margin between; with labels,
// a band on the left (model names) and at the top (sigma) is kept free.
std::vector<SpherePlacement> layout_grid(int rows, int columns, int width, int height,
                                         bool labels = false);
std::vector<SpherePlacement> layout_grid(const GridScene& scene, int width, int height);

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
std::vector<Label> grid_labels(const GridScene& scene, int width, int height);

// Segments around a sphere of this radius so that the polygon's silhouette stays within a quarter
// pixel of the circle (r (1 - cos(pi/n)) <= 0.25), and no finer.
int sphere_segments_for_radius(double radius_px);

} // namespace onlab
