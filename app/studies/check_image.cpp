// onlab check's picture. The spheres are shaded through the GL evaluator at each pixel's normal
// and the difference is composed here from the two models' float values, so that it needs nothing
// of the renderer's sphere programs or of its in-shader difference view. The grid is laid out and
// labelled as `onlab render` lays out and labels a grid with a difference row.
#include "studies/check_image.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "base/numbers.h"
#include "base/stats.h"
#include "brdf/error_units.h"
#include "render/heat.h"
#include "render/labels.h"
#include "render/plot_image.h"
#include "scene/layout.h"

namespace onlab {

namespace {

constexpr int kPlotHeight = 480;
constexpr double kPlotSigma = 0.5, kPlotLightDeg = 45, kRho = 0.8;

// The pixels inside the grid's spheres, each with its row and eval's point (n = +z): the light and
// view turned into the frame of the pixel's normal (the models are isotropic, so any tangent
// serves).
struct SpherePixels {
    std::vector<EvalPoint> points;
    std::vector<size_t> pixels; // y * width + x, from the top-left
    std::vector<int> rows;
};

SpherePixels sphere_pixels(const GridScene& scene, const Frame& frame)
{
    SpherePixels out;
    const glm::dvec3 light = grid_light_direction(scene), view(0, 0, 1);
    for (const SpherePlacement& s : layout_grid(scene, frame)) {
        const double cx = s.center_px.x, cy = frame.height - s.center_px.y, r = s.radius_px;
        const int y0 = std::max(0, int(std::floor(cy - r))),
                  y1 = std::min(frame.height, int(std::ceil(cy + r)));
        const int x0 = std::max(0, int(std::floor(cx - r))),
                  x1 = std::min(frame.width, int(std::ceil(cx + r)));
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                const double dx = (x + 0.5 - cx) / r, dy = -(y + 0.5 - cy) / r;
                if (dx * dx + dy * dy >= 1)
                    continue;
                const glm::dvec3 n(dx, dy, std::sqrt(1 - dx * dx - dy * dy));
                const glm::dvec3 t = glm::normalize(
                    glm::cross(std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0), n));
                const glm::dvec3 b = glm::cross(n, t);
                const auto local = [&](const glm::dvec3& d) {
                    return glm::dvec3(glm::dot(d, t), glm::dot(d, b), glm::dot(d, n));
                };
                out.points.push_back({local(light), local(view), scene.sigmas[s.column], kRho});
                out.pixels.push_back(size_t(y) * frame.width + x);
                out.rows.push_back(s.row);
            }
    }
    return out;
}

struct ShadedGrid {
    Image image;
    DifferenceStats difference;
};

// The shader's row and the closest model's in pi Lr/E0 (the image's radiance at E0 = pi), the
// difference row's |shader - closest| through the heat map (a non-finite value at its top), on
// the background's grey; with the difference row's max and RMS over its discs (ErrorAccumulator's,
// as render's figures: a NaN is left out of them, the report counts it).
ShadedGrid shade_grid(const GlEvaluator& evaluator, const GridScene& scene, const Frame& frame)
{
    const SpherePixels s = sphere_pixels(scene, frame);
    const std::vector<std::vector<float>> values = evaluator.evaluate(s.points);
    ShadedGrid out{
        {frame.width, frame.height,
         std::vector<float>(size_t(frame.width) * frame.height * 3, Renderer::kBackground)},
        {}};
    ErrorAccumulator e;
    for (size_t i = 0; i < s.pixels.size(); ++i) {
        glm::vec3 colour;
        if (s.rows[i] == kCheckDifferenceRow) {
            const double d = error_units(values[0][i], values[1][i], kRho);
            e.add(d);
            colour = heat(std::isfinite(d) ? float(d / scene.difference_scale) : 1.0f);
        } else {
            colour = glm::vec3(float(kPi * values[s.rows[i] == 0 ? 0 : 1][i]));
        }
        for (int c = 0; c < 3; ++c)
            out.image.rgb[s.pixels[i] * 3 + c] = colour[c];
    }
    out.difference = {e.max, e.rms()};
    return out;
}

// The closest model's curve from the double reference, the shader's at the same inputs through
// its GLSL (a user model has no C++ reference).
Image plot(const GlEvaluator& evaluator, const Model& shader, const Model& closest)
{
    PlotCurve reference = plot_curve(closest, kPlotSigma, kRho, PlotAxis::theta_r, kPlotLightDeg);
    PlotCurve mine = reference;
    mine.model = shader;
    std::vector<EvalPoint> points;
    for (const PlotSample& s : mine.samples)
        points.push_back(
            {light_direction(s.theta_i), view_direction(s.theta_r, s.phi), kPlotSigma, kRho});
    const std::vector<float> v = evaluator.evaluate(points).front();
    for (size_t i = 0; i < v.size(); ++i)
        mine.samples[i].value = kPi * v[i];
    PlotPicture p;
    p.curves = {reference, mine};
    // The legend has a third of the width: a user file by its name alone.
    const std::string name = shader.is_user()
                                 ? shader.user_file.substr(shader.user_file.find_last_of('/') + 1)
                                 : shader.name();
    p.names = {closest.name() + " (C++ reference)", name + " (GLSL)"};
    p.light_deg = kPlotLightDeg;
    p.title = "Plane of incidence at theta_i = 45 deg, sigma = 0.5, rho = 0.8";
    p.x_label = "theta_r (deg); negative: past the normal from the light (phi = 180)";
    p.y_label = "pi Lr/E0";
    return draw_plot(p, kCheckWidth, kPlotHeight);
}

void append(Image& to, const Image& part)
{
    to.height += part.height;
    to.rgb.insert(to.rgb.end(), part.rgb.begin(), part.rgb.end());
}

} // namespace

GridScene check_scene(const Model& shader, const Model& closest)
{
    GridScene scene;
    scene.rows = {shader, closest, shader};
    scene.difference_rows = {kCheckDifferenceRow};
    scene.difference_reference = closest;
    scene.difference_scale = kCheckHeatTop;
    scene.sigmas = {0, 0.2, 0.4, 0.6, 0.8, 1.0};
    scene.rho = glm::dvec3(kRho);
    scene.labels = true;
    scene.rows_origin = "onlab check";
    return scene; // render's default light: 45 deg from the view axis, from the upper left
}

CheckPicture check_picture(const ShaderLibrary& library, const Model& shader, const Model& closest,
                           const EvalOptions& options)
{
    const GlEvaluator evaluator(library, {shader, closest}, options);
    CheckPicture p{{}, check_scene(shader, closest), {kCheckWidth, kCheckGridHeight}, {}, {}};
    ShadedGrid grid = shade_grid(evaluator, p.scene, p.grid);
    p.difference = grid.difference;
    // The figures from the values just shaded: difference_stats would call the C++ reference,
    // which a user model has not.
    p.labels =
        render_labels(p.scene, p.grid.width, p.grid.height, [&](int) { return p.difference; });
    draw_labels(grid.image, p.labels);
    p.image = {kCheckWidth, 0, {}};
    append(p.image, grid.image);
    append(p.image, plot(evaluator, shader, closest));
    return p;
}

Image check_image(const ShaderLibrary& library, const Model& shader, const Model& closest,
                  const EvalOptions& options)
{
    return check_picture(library, shader, closest, options).image;
}

} // namespace onlab
