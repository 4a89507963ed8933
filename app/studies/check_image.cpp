// onlab check's picture. The difference is composed here from two float renders of the same
// layout, so that it needs nothing of the renderer's in-shader difference view.
#include "studies/check_image.h"

#include <algorithm>
#include <cmath>

#include "render/eval_gl.h"
#include "render/heat.h"
#include "render/plot_image.h"

namespace onlab {

namespace {

constexpr int kWidth = 960, kRowHeight = 170, kPlotHeight = 480;
constexpr double kPlotSigma = 0.5, kPlotLightDeg = 45, kRho = 0.8;

Image render_row(const ShaderLibrary& library, const Model& m)
{
    GridScene scene;
    scene.rows = {m};
    scene.rho = {kRho, kRho, kRho};
    RenderOptions options;
    options.color_format = GL_RGBA32F; // the difference is taken on these floats
    Renderer renderer(library, kWidth, kRowHeight, options);
    return renderer.render(scene);
}

// |a - b| / rho in pi Lr/(rho E0) (the images hold pi Lr/E0), through the heat map.
Image difference(const Image& a, const Image& b)
{
    Image d{a.width, a.height, std::vector<float>(a.rgb.size())};
    for (size_t p = 0; p + 2 < a.rgb.size(); p += 3) {
        double e = 0;
        for (int c = 0; c < 3; ++c)
            e = std::max(e, std::abs(double(a.rgb[p + c]) - b.rgb[p + c]) / kRho);
        const glm::vec3 h = heat(float(e / kCheckHeatTop));
        d.rgb[p] = h.x, d.rgb[p + 1] = h.y, d.rgb[p + 2] = h.z;
    }
    return d;
}

// The closest model's curve from the double reference, the shader's at the same inputs through
// its GLSL (a user model has no C++ reference).
Image plot(const ShaderLibrary& library, const Model& shader, const Model& closest)
{
    PlotCurve reference = plot_curve(closest, kPlotSigma, kRho, PlotAxis::theta_r, kPlotLightDeg);
    PlotCurve mine = reference;
    mine.model = shader;
    std::vector<EvalPoint> points;
    for (const PlotSample& s : mine.samples)
        points.push_back(
            {light_direction(s.theta_i), view_direction(s.theta_r, s.phi), kPlotSigma, kRho});
    const std::vector<float> v = GlEvaluator(library, {shader}).evaluate(points).front();
    for (size_t i = 0; i < v.size(); ++i)
        mine.samples[i].value = M_PI * v[i];
    PlotPicture p;
    p.curves = {mine, reference};
    p.names = {shader.name() + " (GLSL)", closest.name()};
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

Image check_image(const ShaderLibrary& library, const Model& shader, const Model& closest)
{
    const Image mine = render_row(library, shader), theirs = render_row(library, closest);
    Image out{kWidth, 0, {}};
    append(out, mine);
    append(out, theirs);
    append(out, difference(mine, theirs));
    append(out, plot(library, shader, closest));
    return out;
}

} // namespace onlab
