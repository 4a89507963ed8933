// Writing images through OpenImageIO: encoded in memory, then staged as a run's output
// (base/files.h), so that every write is checked and a failed run leaves no partial file behind.
// Each writer has two forms: into `outputs`, committed by the caller with the run's other files,
// or alone, committed at once. None takes "-": an image is not written to standard output.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "base/files.h"
#include "render/renderer.h"

namespace onlab {

using Metadata = std::vector<std::pair<std::string, std::string>>;

// .png: 8-bit sRGB (OpenImageIO's linear -> sRGB transform); .exr: linear float.
// Throws UsageError naming the path if it cannot be written or the extension is neither.
void write_image(Outputs& outputs, const Image& image, const std::filesystem::path& path,
                 const Metadata& metadata);
void write_image(const Image& image, const std::filesystem::path& path, const Metadata& metadata);

// 8-bit RGB that is already sRGB-encoded (a window's framebuffer, bottom-up as GL reads it), as
// PNG, top row first.
void write_srgb8_png(Outputs& outputs, int width, int height,
                     const std::vector<unsigned char>& rgb_bottom_up,
                     const std::filesystem::path& path, const Metadata& metadata);
void write_srgb8_png(int width, int height, const std::vector<unsigned char>& rgb_bottom_up,
                     const std::filesystem::path& path, const Metadata& metadata);

// Frames as one animated GIF (8-bit sRGB, looping, `frames_per_second`). GIF keeps
// 256 colours a frame: for teaching, not measurement (a numbered .png sequence keeps them all).
void write_gif(Outputs& outputs, const std::vector<Image>& frames,
               const std::filesystem::path& path, const Metadata& metadata, int frames_per_second);
void write_gif(const std::vector<Image>& frames, const std::filesystem::path& path,
               const Metadata& metadata, int frames_per_second);

// A single-channel float image (the lookup tables), as EXR.
void write_float_exr(Outputs& outputs, int width, int height, const std::vector<float>& values,
                     const std::filesystem::path& path, const Metadata& metadata);
void write_float_exr(int width, int height, const std::vector<float>& values,
                     const std::filesystem::path& path, const Metadata& metadata);

// The extension of `path` in lower case ("x.PNG" -> ".png"): the format onlab writes it in.
std::string lower_extension(const std::filesystem::path& path);

// Throws UsageError naming `path` unless its extension is an image format onlab writes (.png,
// .exr), and for "-": the value's fault, whichever option gave it.
void check_image_extension(const std::filesystem::path& path);

// Checks up front that `path` can be written (an image extension, its directory exists and is
// writable, nothing but a regular file under the name: base/files.h), so that a long render does
// not end in an error; throws UsageError naming the path.
void check_writable(const std::filesystem::path& path);

} // namespace onlab
