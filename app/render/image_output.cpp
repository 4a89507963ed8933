// Image output through OpenImageIO.
#include "render/image_output.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "base/errors.h"
#include "base/files.h"
#include "base/parse.h"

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

// `buf` encoded in `path`'s format into memory, then staged: OpenImageIO 2.4's writers (PNG's
// above all) can let a short fwrite or a failed fclose pass as success, so onlab writes the bytes
// itself, each write, the fsync and the close checked (base/files.h). OpenImageIO picks the
// format from the name and never opens it: the bytes go to the IOProxy.
void stage_encoded(Outputs& outputs, OIIO::ImageBuf& buf, const fs::path& path,
                   OIIO::TypeDesc format)
{
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput proxy(bytes);
    buf.set_write_ioproxy(&proxy);
    const bool encoded = buf.write(path.string(), format);
    buf.set_write_ioproxy(nullptr); // the proxy dies with this scope
    if (!encoded)
        throw UsageError("cannot write '" + printable(path.string()) + "': " + buf.geterror());
    outputs.stage(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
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
    check_not_standard_output(path);
    const std::string ext = lower_extension(path);
    if (ext != ".png" && ext != ".exr")
        throw UsageError("'" + printable(path.string()) + "': the extension must be .png or .exr");
}

void check_writable(const fs::path& path)
{
    check_image_extension(path);
    check_output_path(path);
}

void write_image(Outputs& outputs, const Image& image, const fs::path& path,
                 const Metadata& metadata)
{
    check_writable(path);
    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
    add_metadata(spec, metadata);
    OIIO::ImageBuf linear(spec, const_cast<float*>(image.rgb.data()));
    if (lower_extension(path) == ".exr") {
        OIIO::ImageBuf copy =
            linear.copy(OIIO::TypeDesc::FLOAT); // own the pixels; `image` stays untouched
        copy.specmod().attribute("oiio:ColorSpace", "Linear");
        stage_encoded(outputs, copy, path, OIIO::TypeDesc::FLOAT);
        return;
    }
    OIIO::ImageBuf srgb = OIIO::ImageBufAlgo::colorconvert(linear, "linear", "sRGB");
    if (srgb.has_error())
        throw std::runtime_error("linear -> sRGB conversion failed: " + srgb.geterror());
    OIIO::ImageSpec& out_spec = srgb.specmod();
    add_metadata(out_spec, metadata);
    out_spec.attribute("oiio:ColorSpace", "sRGB");
    stage_encoded(outputs, srgb, path, OIIO::TypeDesc::UINT8);
}

void write_srgb8_png(Outputs& outputs, int width, int height, const std::vector<unsigned char>& rgb,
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
    stage_encoded(outputs, buf, path, OIIO::TypeDesc::UINT8);
}

void write_float_exr(Outputs& outputs, int width, int height, const std::vector<float>& values,
                     const fs::path& path, const Metadata& metadata)
{
    check_not_standard_output(path);
    if (lower_extension(path) != ".exr")
        throw UsageError("'" + printable(path.string()) + "': a lookup table is written as .exr");
    check_writable(path);
    OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::FLOAT);
    spec.channelnames = {"Y"};
    add_metadata(spec, metadata);
    OIIO::ImageBuf buf(spec, const_cast<float*>(values.data()));
    OIIO::ImageBuf copy = buf.copy(OIIO::TypeDesc::FLOAT);
    stage_encoded(outputs, copy, path, OIIO::TypeDesc::FLOAT);
}

namespace {

// The frames' specs and 8-bit sRGB pixels, as the GIF writer takes them.
void gif_frames(const std::vector<Image>& frames, const Metadata& metadata, int frames_per_second,
                std::vector<OIIO::ImageSpec>& specs,
                std::vector<std::vector<unsigned char>>& pixels)
{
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
}

} // namespace

void write_gif(Outputs& outputs, const std::vector<Image>& frames, const fs::path& path,
               const Metadata& metadata, int frames_per_second)
{
    check_not_standard_output(path);
    if (lower_extension(path) != ".gif")
        throw UsageError("'" + printable(path.string()) + "': an animation is written as .gif");
    check_output_path(path);
    if (frames.empty())
        throw UsageError("'" + printable(path.string()) + "': an animation needs a frame");
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out || !out->supports("multiimage") || !out->supports("ioproxy"))
        throw EnvironmentError("this OpenImageIO cannot write an animated GIF into memory");
    std::vector<OIIO::ImageSpec> specs;
    std::vector<std::vector<unsigned char>> pixels;
    gif_frames(frames, metadata, frames_per_second, specs, pixels);
    // Into memory, as stage_encoded does, for the same reason: onlab checks the writes itself.
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput proxy(bytes);
    OIIO::Filesystem::IOProxy* p = &proxy;
    specs.front().attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &p);
    bool ok = out->open(path.string(), int(specs.size()), specs.data());
    for (size_t k = 0; ok && k < specs.size(); ++k) {
        if (k > 0)
            ok = out->open(path.string(), specs[k], OIIO::ImageOutput::AppendSubimage);
        ok = ok && out->write_image(OIIO::TypeDesc::UINT8, pixels[k].data());
    }
    ok = out->close() && ok;
    if (!ok)
        throw UsageError("cannot write '" + printable(path.string()) + "': " + out->geterror());
    outputs.stage(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
}

void write_image(const Image& image, const fs::path& path, const Metadata& metadata)
{
    Outputs outputs;
    write_image(outputs, image, path, metadata);
    outputs.commit();
}

void write_srgb8_png(int width, int height, const std::vector<unsigned char>& rgb,
                     const fs::path& path, const Metadata& metadata)
{
    Outputs outputs;
    write_srgb8_png(outputs, width, height, rgb, path, metadata);
    outputs.commit();
}

void write_float_exr(int width, int height, const std::vector<float>& values, const fs::path& path,
                     const Metadata& metadata)
{
    Outputs outputs;
    write_float_exr(outputs, width, height, values, path, metadata);
    outputs.commit();
}

void write_gif(const std::vector<Image>& frames, const fs::path& path, const Metadata& metadata,
               int frames_per_second)
{
    Outputs outputs;
    write_gif(outputs, frames, path, metadata, frames_per_second);
    outputs.commit();
}

} // namespace onlab
