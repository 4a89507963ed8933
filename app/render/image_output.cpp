// Image output through OpenImageIO.
#include "render/image_output.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "base/errors.h"
#include "base/files.h"

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace onlab {

std::string lower_extension(const fs::path& path)
{
    std::string ext = path.extension().string();
    for (char& c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

namespace {

// Writes `buf` as `format` to a temporary sibling of `path`, then renames it into place.
void write_atomically(const OIIO::ImageBuf& buf, const fs::path& path, OIIO::TypeDesc format)
{
    const fs::path tmp = temporary_sibling(path);
    if (!buf.write(tmp.string(), format)) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw UsageError("cannot write '" + path.string() + "': " + buf.geterror());
    }
    commit_temporary(tmp, path);
}

void add_metadata(OIIO::ImageSpec& spec, const Metadata& metadata)
{
    std::string description;
    for (const auto& [key, value] : metadata) {
        spec.attribute("onlab:" + key, value);
        description += (description.empty() ? "" : "; ") + key + "=" + value;
    }
    spec.attribute("ImageDescription", description);
    spec.attribute("Software", "onlab " ONLAB_VERSION);
    // The same command must write the same bytes: OpenEXR output otherwise stamps the time.
    spec.attribute("DateTime", "");
}

} // namespace

void check_image_extension(const fs::path& path)
{
    const std::string ext = lower_extension(path);
    if (ext != ".png" && ext != ".exr")
        throw UsageError("'" + path.string() + "': the extension must be .png or .exr");
}

void check_writable(const fs::path& path)
{
    check_image_extension(path);
    check_output_path(path);
}

void write_image(const Image& image, const fs::path& path, const Metadata& metadata)
{
    check_writable(path);
    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
    add_metadata(spec, metadata);
    OIIO::ImageBuf linear(spec, const_cast<float*>(image.rgb.data()));
    if (lower_extension(path) == ".exr") {
        OIIO::ImageBuf copy =
            linear.copy(OIIO::TypeDesc::FLOAT); // own the pixels; `image` stays untouched
        copy.specmod().attribute("oiio:ColorSpace", "Linear");
        write_atomically(copy, path, OIIO::TypeDesc::FLOAT);
        return;
    }
    OIIO::ImageBuf srgb = OIIO::ImageBufAlgo::colorconvert(linear, "linear", "sRGB");
    if (srgb.has_error())
        throw std::runtime_error("linear -> sRGB conversion failed: " + srgb.geterror());
    OIIO::ImageSpec& out_spec = srgb.specmod();
    add_metadata(out_spec, metadata);
    out_spec.attribute("oiio:ColorSpace", "sRGB");
    write_atomically(srgb, path, OIIO::TypeDesc::UINT8);
}

void write_srgb8_png(int width, int height, const std::vector<unsigned char>& rgb,
                     const fs::path& path, const Metadata& metadata)
{
    check_writable(path);
    OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    add_metadata(spec, metadata);
    spec.attribute("oiio:ColorSpace", "sRGB");
    OIIO::ImageBuf buf(spec);
    const size_t row = size_t(width) * 3;
    for (int y = 0; y < height; ++y) // GL's rows run bottom-up
        buf.set_pixels(OIIO::ROI(0, width, y, y + 1), OIIO::TypeDesc::UINT8,
                       &rgb[size_t(height - 1 - y) * row]);
    write_atomically(buf, path, OIIO::TypeDesc::UINT8);
}

void write_float_exr(int width, int height, const std::vector<float>& values, const fs::path& path,
                     const Metadata& metadata)
{
    if (lower_extension(path) != ".exr")
        throw UsageError("'" + path.string() + "': a lookup table is written as .exr");
    check_writable(path);
    OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::FLOAT);
    spec.channelnames = {"Y"};
    add_metadata(spec, metadata);
    OIIO::ImageBuf buf(spec, const_cast<float*>(values.data()));
    write_atomically(buf.copy(OIIO::TypeDesc::FLOAT), path, OIIO::TypeDesc::FLOAT);
}

void write_gif(const std::vector<Image>& frames, const fs::path& path, const Metadata& metadata,
               int frames_per_second)
{
    if (lower_extension(path) != ".gif")
        throw UsageError("'" + path.string() + "': an animation is written as .gif");
    check_output_path(path);
    if (frames.empty())
        throw UsageError("'" + path.string() + "': an animation needs a frame");
    const fs::path tmp = temporary_sibling(path);
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out || !out->supports("multiimage"))
        throw EnvironmentError("this OpenImageIO cannot write an animated GIF");
    std::vector<OIIO::ImageSpec> specs;
    std::vector<std::vector<unsigned char>> pixels;
    for (const Image& frame : frames) {
        OIIO::ImageSpec spec(frame.width, frame.height, 3, OIIO::TypeDesc::FLOAT);
        OIIO::ImageBuf linear(spec, const_cast<float*>(frame.rgb.data()));
        const OIIO::ImageBuf srgb = OIIO::ImageBufAlgo::colorconvert(linear, "linear", "sRGB");
        pixels.emplace_back(size_t(frame.width) * frame.height * 3);
        srgb.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, pixels.back().data());
        OIIO::ImageSpec out_spec(frame.width, frame.height, 3, OIIO::TypeDesc::UINT8);
        add_metadata(out_spec, metadata);
        const int rate[2] = {frames_per_second, 1};
        out_spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
        out_spec.attribute("gif:LoopCount", 0); // for ever
        specs.push_back(out_spec);
    }
    bool ok = out->open(tmp.string(), int(specs.size()), specs.data());
    for (size_t k = 0; ok && k < specs.size(); ++k) {
        if (k > 0)
            ok = out->open(tmp.string(), specs[k], OIIO::ImageOutput::AppendSubimage);
        ok = ok && out->write_image(OIIO::TypeDesc::UINT8, pixels[k].data());
    }
    ok = out->close() && ok;
    if (!ok) {
        const std::string why = out->geterror();
        std::error_code ec;
        fs::remove(tmp, ec);
        throw UsageError("cannot write '" + path.string() + "': " + why);
    }
    commit_temporary(tmp, path);
}

} // namespace onlab
