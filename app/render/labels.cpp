// Headless labels through OpenImageIO.
#include "render/labels.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "base/errors.h"
#include "render/heat.h"

namespace OIIO = OIIO_NAMESPACE;

namespace onlab {

const char* label_font_path() { return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"; }

void require_label_font()
{
    if (!std::filesystem::exists(label_font_path()))
        throw EnvironmentError(std::string("the labels need the font ") + label_font_path() +
                               " (Debian package fonts-dejavu-core)");
}

LabelFont render_label_font(int width, int height)
{
    require_label_font();
    const char* font = label_font_path();
    // OpenImageIO draws a centred text from its extent's left edge; a left-aligned one from its
    // origin, which the extent may start past: the width to the extent's right edge covers both.
    const MeasureText measure = [font](const std::string& text, int size) {
        const OIIO::ROI r = OIIO::ImageBufAlgo::text_size(text, size, font);
        return TextExtent{double(std::max(r.xend, r.width())), double(r.height())};
    };
    const int size = std::max(11, static_cast<int>(label_bands(width, height).y * 0.45));
    return {measure, size, 8};
}

FittedLabels render_labels(const GridScene& scene, int width, int height, const StatsOfRow& stats)
{
    return fit_labels(
        scene, {width, height}, render_label_font(width, height),
        stats ? stats : [&](int row) { return difference_stats(scene, row); });
}

namespace {

void fill(OIIO::ImageBuf& buf, const Box& b, const glm::vec3& c)
{
    const float colour[3] = {c.x, c.y, c.z};
    OIIO::ImageBufAlgo::fill(buf, colour,
                             OIIO::ROI(int(std::lround(b.x0)), int(std::lround(b.x1)),
                                       int(std::lround(b.y0)), int(std::lround(b.y1))));
}

// The bar one pixel column at a time, each the heat map at the column's centre; the saturation
// marker a triangle in the top's colour, pointing right.
void draw_bar(OIIO::ImageBuf& buf, const ColourBar& c)
{
    const int x0 = int(std::lround(c.bar.x0)), x1 = int(std::lround(c.bar.x1));
    for (int x = x0; x < x1; ++x)
        fill(buf, {double(x), c.bar.y0, double(x + 1), c.bar.y1},
             heat(float((x - x0 + 0.5) / (x1 - x0))));
    if (!c.saturated)
        return;
    const double w = c.beyond.x1 - c.beyond.x0, mid = 0.5 * (c.beyond.y0 + c.beyond.y1);
    for (int x = int(std::lround(c.beyond.x0)); x < int(std::lround(c.beyond.x1)); ++x) {
        const double half = 0.5 * (c.beyond.y1 - c.beyond.y0) * (c.beyond.x1 - x - 0.5) / w;
        fill(buf, {double(x), mid - half, double(x + 1), mid + half}, heat(1.0f));
    }
}

} // namespace

void draw_labels(Image& image, const FittedLabels& fitted)
{
    OIIO::ImageBuf buf(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT),
                       image.rgb.data());
    for (const ColourBar& c : fitted.bars)
        draw_bar(buf, c);
    const float white[3] = {1.0f, 1.0f, 1.0f};
    for (const FittedLabel& l : fitted.labels) {
        if (l.backdrop)
            fill(buf, {l.box.x0 - 2, l.box.y0 - 2, l.box.x1 + 2, l.box.y1 + 2}, glm::vec3(0.01f));
        OIIO::ImageBufAlgo::render_text(buf, int(l.x), int(l.y), l.text, l.size, label_font_path(),
                                        white,
                                        l.centred ? OIIO::ImageBufAlgo::TextAlignX::Center
                                                  : OIIO::ImageBufAlgo::TextAlignX::Left,
                                        OIIO::ImageBufAlgo::TextAlignY::Center);
    }
}

} // namespace onlab
