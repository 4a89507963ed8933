// Headless labels through OpenImageIO.
#include "render/labels.h"

#include <filesystem>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "base/errors.h"

namespace OIIO = OIIO_NAMESPACE;

namespace onlab {

void draw_labels(Image& image, const GridScene& scene)
{
    const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    if (!std::filesystem::exists(font))
        throw EnvironmentError(std::string("the labels need the font ") + font +
                               " (Debian package fonts-dejavu-core)");
    OIIO::ImageBuf buf(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT),
                       image.rgb.data());
    const std::vector<Label> labels = grid_labels(scene, {image.width, image.height});
    int size = std::max(11, static_cast<int>(label_bands(image.width, image.height).y * 0.45));
    // Narrow columns: shrink the text until every column label fits its column (neighbouring
    // centres are a column apart), down to 8 px, below which it stops being legible.
    double column = image.width;
    for (size_t i = 0; i + 1 < labels.size(); ++i)
        if (labels[i].centred && labels[i + 1].centred && labels[i].y == labels[i + 1].y)
            column = std::min(column, std::abs(labels[i + 1].x - labels[i].x));
    for (const Label& label : labels)
        if (label.centred)
            while (size > 8 && OIIO::ImageBufAlgo::text_size(label.text, size, font).width() >
                                   0.92 * column)
                --size;
    const float white[3] = {1.0f, 1.0f, 1.0f};
    for (const Label& label : labels) {
        const OIIO::ImageBufAlgo::TextAlignX align = label.centred
                                                         ? OIIO::ImageBufAlgo::TextAlignX::Center
                                                         : OIIO::ImageBufAlgo::TextAlignX::Left;
        OIIO::ImageBufAlgo::render_text(buf, int(label.x), int(label.y), label.text, size, font,
                                        white, align, OIIO::ImageBufAlgo::TextAlignY::Center);
    }
}

} // namespace onlab
