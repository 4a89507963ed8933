// Headless labels through OpenImageIO.
#include "render/labels.h"

#include <filesystem>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "cli/errors.h"

namespace OIIO = OIIO_NAMESPACE;

namespace onlab {

void draw_labels(Image& image, const GridScene& scene)
{
    const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    if (!std::filesystem::exists(font))
        throw EnvironmentError(std::string("--labels needs the font ") + font +
                               " (Debian package fonts-dejavu-core)");
    OIIO::ImageBuf buf(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT),
                       image.rgb.data());
    const int size =
        std::max(11, static_cast<int>(label_bands(image.width, image.height).y * 0.45));
    const float white[3] = {1.0f, 1.0f, 1.0f};
    for (const Label& label : grid_labels(scene, image.width, image.height)) {
        const OIIO::ImageBufAlgo::TextAlignX align = label.centred
                                                         ? OIIO::ImageBufAlgo::TextAlignX::Center
                                                         : OIIO::ImageBufAlgo::TextAlignX::Left;
        OIIO::ImageBufAlgo::render_text(buf, int(label.x), int(label.y), label.text, size, font,
                                        white, align, OIIO::ImageBufAlgo::TextAlignY::Center);
    }
}

} // namespace onlab
