// The lookup table's preview: tone map, plot, axes and colour bar, drawn with OpenImageIO.
#include "render/lut_preview.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "base/format.h"
#include "render/heat.h"
#include "render/labels.h"

namespace OIIO = OIIO_NAMESPACE;

namespace onlab {

namespace {

using L = LutPreviewLayout;
constexpr int kBarX = L::plot_x + L::plot + 30, kBarWidth = 24, kTextSize = 12;

double tone(double v) { return std::copysign(std::log10(1.0 + std::abs(v)), v); }

// The (continuous) texel that holds cosine c along an axis: the layouts of lut/sin_tan_lut.h.
double texel_of_cos(LutMapping m, int n, double c)
{
    switch (m) {
    case LutMapping::sqrt_centred: return std::sqrt(std::max(0.0, 1 - c)) * (n - 1);
    case LutMapping::cos_centred: return c * (n - 1);
    case LutMapping::chapter_offset: return (c + 1) * n / 2;
    case LutMapping::chapter_centred: return (c + 1) * n / 2 - 0.5;
    }
    return 0;
}

// Where along the plot texel k's centre lies, in pixels.
double pixel_of_texel(double k, int n) { return std::clamp((k + 0.5) * L::plot / n, 0.0, 512.0); }

void fill(OIIO::ImageBuf& buf, int x0, int y0, int x1, int y1, const glm::vec3& c)
{
    const float colour[3] = {c.x, c.y, c.z};
    OIIO::ImageBufAlgo::fill(buf, colour, OIIO::ROI(x0, x1, y0, y1));
}

void text(OIIO::ImageBuf& buf, int x, int y, const std::string& s, OIIO::ImageBufAlgo::TextAlignX a)
{
    const float white[3] = {0.9f, 0.9f, 0.9f};
    OIIO::ImageBufAlgo::render_text(buf, x, y, s, kTextSize, label_font_path(), white, a,
                                    OIIO::ImageBufAlgo::TextAlignY::Center);
}

// The axes' ticks at round cosines, labelled, and the axes' names.
void axes(OIIO::ImageBuf& buf, LutMapping m, int n)
{
    const bool chapter = m == LutMapping::chapter_offset || m == LutMapping::chapter_centred;
    const std::vector<double> ticks = chapter ? std::vector<double>{-1, -0.5, 0, 0.5, 1}
                                              : std::vector<double>{0, 0.25, 0.5, 0.75, 0.9, 1};
    const glm::vec3 grey(0.6f);
    for (double c : ticks) {
        const int p = int(std::lround(pixel_of_texel(texel_of_cos(m, n, c), n)));
        const int x = L::plot_x + p, y = L::plot_y + p;
        fill(buf, x, L::plot_y + L::plot, x + 1, L::plot_y + L::plot + 6, grey);
        text(buf, x, L::plot_y + L::plot + 16, format_text("%g", c),
             OIIO::ImageBufAlgo::TextAlignX::Center);
        fill(buf, L::plot_x - 6, y, L::plot_x, y + 1, grey);
        text(buf, L::plot_x - 9, y, format_text("%g", c), OIIO::ImageBufAlgo::TextAlignX::Right);
    }
    text(buf, L::plot_x + L::plot / 2, L::plot_y + L::plot + 38, "N.V (texel column x)",
         OIIO::ImageBufAlgo::TextAlignX::Center);
    text(buf, L::plot_x - 9, L::plot_y - 14, "N.L (row y)", OIIO::ImageBufAlgo::TextAlignX::Right);
}

// The colour bar, linear in s from s_max at the top to s_min at the bottom, labelled in table
// values: the extremes, 0, and the powers of ten between, where there is room.
void colour_bar(OIIO::ImageBuf& buf, const LutToneMap& t, double v_min, double v_max)
{
    const double span = t.s_max - t.s_min;
    const auto y_of = [&](double s) {
        return L::plot_y + (span > 0 ? (t.s_max - s) / span * L::plot : 0.0);
    };
    for (int y = 0; y < L::plot; ++y) {
        const double s = t.s_max - (y + 0.5) / L::plot * span;
        fill(buf, kBarX, L::plot_y + y, kBarX + kBarWidth, L::plot_y + y + 1,
             t.colour(std::copysign(std::pow(10.0, std::abs(s)) - 1.0, s)));
    }
    std::vector<double> values{v_max, v_min, 0};
    for (double p = 1; p < std::max(std::abs(v_min), std::abs(v_max)); p *= 10)
        values.insert(values.end(), {p, -p});
    std::vector<double> kept_y;
    for (double v : values) {
        if (v < v_min || v > v_max)
            continue;
        const double y = y_of(tone(v));
        if (std::any_of(kept_y.begin(), kept_y.end(),
                        [&](double k) { return std::abs(k - y) < 14; }))
            continue;
        kept_y.push_back(y);
        fill(buf, kBarX + kBarWidth, int(y), kBarX + kBarWidth + 5, int(y) + 1, glm::vec3(0.6f));
        text(buf, kBarX + kBarWidth + 8, int(y), format_text("%.3g", v),
             OIIO::ImageBufAlgo::TextAlignX::Left);
    }
}

} // namespace

glm::vec3 cool(float t)
{
    t = std::clamp(t, 0.0f, 1.0f);
    const glm::vec3 c[] = {
        {0.0f, 0.0f, 0.0f}, {0.0f, 0.05f, 0.3f}, {0.05f, 0.35f, 0.8f}, {0.6f, 0.85f, 1.0f}};
    const int i = std::min(2, static_cast<int>(t * 3));
    return glm::mix(c[i], c[i + 1], t * 3 - float(i));
}

glm::vec3 LutToneMap::colour(double value) const
{
    if (!std::isfinite(value))
        return {1.0f, 0.0f, 1.0f};
    const double s = tone(value);
    if (s >= 0)
        return heat(s_max > 0 ? float(s / s_max) : 0.0f);
    return cool(float(s / s_min));
}

LutToneMap lut_tone_map(const SinTanLut& lut)
{
    LutToneMap t;
    for (float v : lut.texels)
        if (std::isfinite(v)) {
            t.s_min = std::min(t.s_min, tone(v));
            t.s_max = std::max(t.s_max, tone(v));
        }
    return t;
}

void write_lut_preview(Outputs& outputs, const SinTanLut& lut, LutMapping mapping,
                       const std::string& title, const std::filesystem::path& path,
                       Metadata metadata)
{
    require_label_font();
    const LutToneMap t = lut_tone_map(lut);
    Image image{L::width, L::height, std::vector<float>(size_t(L::width) * L::height * 3, 0.02f)};
    OIIO::ImageBuf buf(OIIO::ImageSpec(L::width, L::height, 3, OIIO::TypeDesc::FLOAT),
                       image.rgb.data());
    const int n = lut.size;
    double v_min = 0, v_max = 0;
    size_t non_finite = 0;
    for (int py = 0; py < L::plot; ++py)
        for (int px = 0; px < L::plot; ++px) {
            const size_t x = size_t((px + 0.5) * n / L::plot), y = size_t((py + 0.5) * n / L::plot);
            const glm::vec3 c = t.colour(lut.texels[y * size_t(n) + x]);
            float* p = &image.rgb[(size_t(L::plot_y + py) * L::width + L::plot_x + px) * 3];
            p[0] = c.x, p[1] = c.y, p[2] = c.z;
        }
    for (float v : lut.texels) {
        non_finite += std::isfinite(v) ? 0 : 1;
        v_min = std::isfinite(v) ? std::min(v_min, double(v)) : v_min;
        v_max = std::isfinite(v) ? std::max(v_max, double(v)) : v_max;
    }
    axes(buf, mapping, n);
    colour_bar(buf, t, v_min, v_max);
    std::string map =
        "s = sign(v) log10(1 + |v|); s >= 0: heat(s / " + format_text("%.4g", t.s_max) + ")";
    if (t.s_min < 0)
        map += ", s < 0: blue, cool(s / " + format_text("%.4g", t.s_min) + ")";
    text(buf, L::plot_x, 18, title, OIIO::ImageBufAlgo::TextAlignX::Left);
    text(buf, L::plot_x, 38, "colour: " + map, OIIO::ImageBufAlgo::TextAlignX::Left);
    metadata.insert(
        metadata.end(),
        {{"preview_tone_map",
          map + " (heat: glsl/heat.glsl, black to white; cool: black, (0, 0.05, 0.3), (0.05, 0.35, "
                "0.8), (0.6, "
                "0.85, 1) at 0, 1/3, 2/3, 1; linear RGB; non-finite texels magenta)"},
         {"preview_s_min", format_text("%.9g", t.s_min)},
         {"preview_s_max", format_text("%.9g", t.s_max)},
         {"preview_value_range", format_text("%.9g", v_min) + " " + format_text("%.9g", v_max)},
         {"preview_non_finite_texels", std::to_string(non_finite)},
         {"preview_plot", std::to_string(L::plot_x) + " " + std::to_string(L::plot_y) + " " +
                              std::to_string(L::plot) + " " + std::to_string(L::plot) +
                              " (left, top, width, height in pixels; texel (x, y) shows at the "
                              "pixels from (left + x * width / size, top + y * height / size), "
                              "row 0 at the top)"}});
    write_image(outputs, image, path, metadata);
}

} // namespace onlab
