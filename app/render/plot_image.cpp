// Drawing a plot into an image: lines stamped along each segment, text through OpenImageIO.
#include "render/plot_image.h"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "base/format.h"
#include "base/numbers.h"
#include "render/labels.h"

namespace OIIO = OIIO_NAMESPACE;

namespace onlab {

namespace {

using Colour = glm::vec3;

// Distinct on white, in linear RGB.
const Colour kPalette[] = {{0.0f, 0.0f, 0.0f},   {0.85f, 0.25f, 0.0f}, {0.0f, 0.25f, 0.8f},
                           {0.05f, 0.5f, 0.05f}, {0.6f, 0.0f, 0.45f},  {0.55f, 0.4f, 0.0f},
                           {0.0f, 0.45f, 0.45f}, {0.4f, 0.4f, 0.4f}};
const Colour kAxis{0.0f, 0.0f, 0.0f}, kGrid{0.75f, 0.75f, 0.75f};

struct Canvas {
    OIIO::ImageBuf& buf;
    int size; // the text size
};

void dot(Canvas& c, double x, double y, double half, const Colour& colour)
{
    const float rgb[3] = {colour.x, colour.y, colour.z};
    OIIO::ImageBufAlgo::fill(c.buf, rgb,
                             OIIO::ROI(int(std::floor(x - half)), int(std::floor(x + half)) + 1,
                                       int(std::floor(y - half)), int(std::floor(y + half)) + 1));
}

// A line of `width` px, stamped every half pixel: no anti-aliasing, the same pixels every run.
void line(Canvas& c, double x0, double y0, double x1, double y1, double width, const Colour& col)
{
    const int steps = std::max(1, int(std::ceil(2 * std::hypot(x1 - x0, y1 - y0))));
    for (int k = 0; k <= steps; ++k) {
        const double t = double(k) / steps;
        dot(c, x0 + t * (x1 - x0), y0 + t * (y1 - y0), 0.5 * (width - 1), col);
    }
}

using Align = OIIO::ImageBufAlgo::TextAlignX;

void text(Canvas& c, double x, double y, const std::string& s, Align align, int size = 0,
          const Colour& colour = kAxis)
{
    const float rgb[3] = {colour.x, colour.y, colour.z};
    OIIO::ImageBufAlgo::render_text(c.buf, int(x), int(y), s, size ? size : c.size,
                                    label_font_path(), rgb, align,
                                    OIIO::ImageBufAlgo::TextAlignY::Center);
}

double tick_step(double top) { return top <= 0.5 ? 0.1 : top <= 1.2 ? 0.2 : 0.5; }

struct Area {
    double x0, y0, x1, y1; // pixels, y down
};

// Cartesian: x from -90 to 90 deg, y from 0 to top; grid lines at 30 deg and at each tick.
void draw_cartesian(Canvas& c, const PlotPicture& p, const Area& a, double top)
{
    const auto X = [&](double deg) { return a.x0 + (deg + 90) / 180 * (a.x1 - a.x0); };
    const auto Y = [&](double v) { return a.y1 - v / top * (a.y1 - a.y0); };
    for (int deg = -90; deg <= 90; deg += 30) {
        line(c, X(deg), a.y0, X(deg), a.y1, deg == 0 ? 2 : 1, deg == 0 ? kAxis : kGrid);
        text(c, X(deg), a.y1 + 0.9 * c.size, std::to_string(deg), Align::Center);
    }
    for (double v = 0; v <= top + 1e-9; v += tick_step(top)) {
        line(c, a.x0, Y(v), a.x1, Y(v), 1, kGrid);
        text(c, a.x0 - 0.5 * c.size, Y(v), format_text("%.2g", v), Align::Right);
    }
    line(c, a.x0, a.y1, a.x1, a.y1, 2, kAxis);
    line(c, a.x0, a.y0, a.x0, a.y1, 2, kAxis);
    text(c, 0.5 * (a.x0 + a.x1), a.y1 + 2.4 * c.size, p.x_label, Align::Center);
    for (size_t k = 0; k < p.curves.size(); ++k) {
        const std::vector<PlotSample>& s = p.curves[k].samples;
        for (size_t i = 1; i < s.size(); ++i)
            line(c, X(s[i - 1].x_deg), Y(std::min(s[i - 1].value, top)), X(s[i].x_deg),
                 Y(std::min(s[i].value, top)), 3, kPalette[k % 8]);
    }
}

// Polar: the normal up, theta_r as the angle from it (negative to the left), the value as the
// distance from the centre; rings at each tick, spokes every 30 deg, the light's direction dashed.
void draw_polar(Canvas& c, const PlotPicture& p, const Area& a, double top)
{
    const double cx = 0.5 * (a.x0 + a.x1), cy = a.y1;
    const double radius = std::min(0.5 * (a.x1 - a.x0), a.y1 - a.y0);
    const auto at = [&](double deg, double v, double& x, double& y) {
        const double t = deg * kPi / 180, r = std::min(v, top) / top * radius;
        x = cx + r * std::sin(t); // positive: the light's side, drawn on the right
        y = cy - r * std::cos(t);
    };
    for (double v = tick_step(top); v <= top + 1e-9; v += tick_step(top)) {
        double px = 0, py = 0, qx = 0, qy = 0;
        for (int d = -90; d < 90; ++d) {
            at(d, v, px, py);
            at(d + 1, v, qx, qy);
            line(c, px, py, qx, qy, 1, kGrid);
        }
        at(0, v, px, py);
        text(c, px + 0.3 * c.size, py + 0.6 * c.size, format_text("%.2g", v), Align::Left,
             c.size * 4 / 5);
    }
    for (int deg = -90; deg <= 90; deg += 30) {
        double x = 0, y = 0;
        at(deg, top, x, y);
        line(c, cx, cy, x, y, deg == 0 ? 2 : 1, deg == 0 ? kAxis : kGrid);
        at(deg, 1.07 * top, x, y);
        text(c, x, y - (std::abs(deg) == 90 ? 0.8 * c.size : 0), std::to_string(deg),
             Align::Center);
    }
    double lx = 0, ly = 0;
    at(p.light_deg, top, lx, ly);
    for (int k = 0; k < 20; k += 2) // dashed
        line(c, cx + (lx - cx) * k / 20, cy + (ly - cy) * k / 20, cx + (lx - cx) * (k + 1) / 20,
             cy + (ly - cy) * (k + 1) / 20, 2, kPalette[1] * 0.5f + 0.5f);
    text(c, lx, ly - 0.8 * c.size, "light", Align::Center, c.size, kPalette[1]);
    line(c, a.x0, cy, a.x1, cy, 2, kAxis);
    text(c, cx, cy + 1.2 * c.size, p.x_label, Align::Center);
    for (size_t k = 0; k < p.curves.size(); ++k) {
        const std::vector<PlotSample>& s = p.curves[k].samples;
        for (size_t i = 1; i < s.size(); ++i) {
            double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
            at(s[i - 1].x_deg, s[i - 1].value, x0, y0);
            at(s[i].x_deg, s[i].value, x1, y1);
            line(c, x0, y0, x1, y1, 3, kPalette[k % 8]);
        }
    }
}

void legend(Canvas& c, const PlotPicture& p, double x, double y)
{
    for (size_t k = 0; k < p.names.size(); ++k) {
        const double row = y + 1.5 * c.size * k;
        line(c, x, row, x + 2.0 * c.size, row, 3, kPalette[k % 8]);
        text(c, x + 2.5 * c.size, row, p.names[k], Align::Left);
    }
}

} // namespace

double plot_top(const std::vector<PlotCurve>& curves)
{
    double top = 0.2;
    for (const PlotCurve& c : curves)
        for (const PlotSample& s : c.samples)
            top = std::max(top, 1.1 * s.value);
    const double step = tick_step(top);
    return std::ceil(top / step - 1e-9) * step;
}

Image draw_plot(const PlotPicture& p, int width, int height)
{
    require_label_font();
    Image image{width, height, std::vector<float>(size_t(width) * height * 3, 1.0f)};
    OIIO::ImageBuf buf(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT), image.rgb.data());
    Canvas c{buf, std::max(11, height / 45)};
    const double legend_w = 0.3 * width;
    const Area a{5.0 * c.size, 3.0 * c.size, width - legend_w - 1.5 * c.size,
                 height - 3.5 * c.size};
    text(c, 0.5 * width, 1.2 * c.size, p.title, Align::Center, c.size * 6 / 5);
    const double top = plot_top(p.curves);
    if (p.polar)
        draw_polar(c, p, a, top);
    else
        draw_cartesian(c, p, a, top);
    text(c, width - legend_w, a.y0 + 0.5 * c.size, p.y_label, Align::Left);
    legend(c, p, width - legend_w, a.y0 + 2.5 * c.size);
    return image;
}

} // namespace onlab
