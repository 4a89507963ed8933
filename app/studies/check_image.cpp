// onlab check's picture. The rows are shaded through the GL evaluator at each pixel's normal and
// the difference is composed here from the two float rows, so that it needs nothing of the
// renderer's sphere programs or of its in-shader difference view.
#include "studies/check_image.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "render/heat.h"
#include "render/plot_image.h"

namespace onlab {

namespace {

constexpr int kWidth = 960, kRowHeight = 170, kPlotHeight = 480, kColumns = 6;
constexpr double kPlotSigma = 0.5, kPlotLightDeg = 45, kRho = 0.8;
constexpr double kRowSigmas[kColumns] = {0, 0.2, 0.4, 0.6, 0.8, 1.0};

// The render command's default light (45 deg from the view axis, 135 about it) and the view
// along +z, both in the camera frame.
glm::dvec3 row_light()
{
    const double t = 45 * M_PI / 180, p = 135 * M_PI / 180;
    return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

// One row of spheres, sigma by column: eval's points (n = +z) for each pixel inside a sphere,
// with the pixel's index; the light and view turned into the frame of its normal (the models
// are isotropic, so any tangent serves).
std::vector<EvalPoint> row_points(std::vector<size_t>& pixels)
{
    std::vector<EvalPoint> points;
    const double cell = double(kWidth) / kColumns, radius = 0.42 * std::min(cell, 1.0 * kRowHeight);
    const glm::dvec3 light = row_light(), view(0, 0, 1);
    for (int y = 0; y < kRowHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const int column = std::min(kColumns - 1, int(x / cell));
            const double dx = (x + 0.5 - (column + 0.5) * cell) / radius;
            const double dy = -(y + 0.5 - 0.5 * kRowHeight) / radius;
            if (dx * dx + dy * dy >= 1)
                continue;
            const glm::dvec3 n(dx, dy, std::sqrt(1 - dx * dx - dy * dy));
            const glm::dvec3 t = glm::normalize(
                glm::cross(std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0), n));
            const glm::dvec3 b = glm::cross(n, t);
            const auto local = [&](const glm::dvec3& d) {
                return glm::dvec3(glm::dot(d, t), glm::dot(d, b), glm::dot(d, n));
            };
            points.push_back({local(light), local(view), kRowSigmas[column], kRho});
            pixels.push_back(size_t(y) * kWidth + x);
        }
    return points;
}

// pi Lr/E0 (the image's radiance at E0 = pi) of each model, on the background's grey.
std::vector<Image> shade_rows(const GlEvaluator& evaluator, size_t models)
{
    std::vector<size_t> pixels;
    const std::vector<EvalPoint> points = row_points(pixels);
    const std::vector<std::vector<float>> values = evaluator.evaluate(points);
    std::vector<Image> rows;
    for (size_t m = 0; m < models; ++m) {
        Image row{kWidth, kRowHeight,
                  std::vector<float>(size_t(kWidth) * kRowHeight * 3, Renderer::kBackground)};
        for (size_t i = 0; i < pixels.size(); ++i)
            for (int c = 0; c < 3; ++c)
                row.rgb[pixels[i] * 3 + c] = float(M_PI * values[m][i]);
        rows.push_back(row);
    }
    return rows;
}

// |a - b| / rho in pi Lr/(rho E0) through the heat map; a non-finite value shows at its top.
Image difference(const Image& a, const Image& b)
{
    Image d{a.width, a.height, std::vector<float>(a.rgb.size())};
    for (size_t p = 0; p + 2 < a.rgb.size(); p += 3) {
        double e = 0;
        for (int c = 0; c < 3; ++c) {
            const double x = std::abs(double(a.rgb[p + c]) - b.rgb[p + c]) / kRho;
            e = std::isfinite(x) ? std::max(e, x) : kCheckHeatTop;
        }
        const glm::vec3 h = heat(float(e / kCheckHeatTop));
        d.rgb[p] = h.x, d.rgb[p + 1] = h.y, d.rgb[p + 2] = h.z;
    }
    return d;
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
        mine.samples[i].value = M_PI * v[i];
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
    return draw_plot(p, kWidth, kPlotHeight);
}

void append(Image& to, const Image& part)
{
    to.height += part.height;
    to.rgb.insert(to.rgb.end(), part.rgb.begin(), part.rgb.end());
}

} // namespace

Image check_image(const ShaderLibrary& library, const Model& shader, const Model& closest,
                  const EvalOptions& options)
{
    const GlEvaluator evaluator(library, {shader, closest}, options);
    const std::vector<Image> rows = shade_rows(evaluator, 2);
    Image out{kWidth, 0, {}};
    append(out, rows[0]);
    append(out, rows[1]);
    append(out, difference(rows[0], rows[1]));
    append(out, plot(evaluator, shader, closest));
    return out;
}

} // namespace onlab
