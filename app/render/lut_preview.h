// A viewable picture of a sin*tan lookup table (`onlab lut --preview`): the values tone-mapped to
// colours, with the axes (x = N.V, y = N.L) and a colour bar labelled in table values. A plain
// conversion of the EXR clips almost everything to white: onlab's table runs from 0 to 511, the
// chapter's from -2.3e7 to 256.
#pragma once

#include <filesystem>
#include <string>

#include <glm/vec3.hpp>

#include "lut/sin_tan_lut.h"
#include "render/image_output.h"

namespace onlab {

// The picture's size, and where the table lies in it: the plot's left and top edges and its side
// (texel (x, y) fills the pixels from plot_x + x * plot / size, row 0 at the top).
struct LutPreviewLayout {
    static constexpr int width = 740, height = 640, plot_x = 80, plot_y = 56, plot = 512;
};

// The tone map: s = sign(v) log10(1 + |v|); s >= 0 shows heat(s / s_max) (glsl/heat.glsl), s < 0
// shows cool(-s / -s_min), s_max and s_min over the table's finite texels; a non-finite texel is
// magenta. Linear RGB.
struct LutToneMap {
    double s_min = 0, s_max = 0;
    glm::vec3 colour(double value) const;
};
LutToneMap lut_tone_map(const SinTanLut& lut);
glm::vec3 cool(float t); // black -> dark blue -> blue -> pale cyan over [0, 1]

// Stages the picture in `outputs` as PNG (8-bit sRGB) with `metadata` and the tone map's. `title`
// names the table in the picture. Throws UsageError naming the path if it cannot be written,
// EnvironmentError if the labels' font is missing.
void write_lut_preview(Outputs& outputs, const SinTanLut& lut, LutMapping mapping,
                       const std::string& title, const std::filesystem::path& path,
                       Metadata metadata);

} // namespace onlab
