// `onlab render --sweep PARAM=FROM:TO:N`: the same scene drawn N times, one parameter stepped
// evenly from FROM to TO, each frame captioned with its value; written as an animated GIF or a
// numbered image sequence. The renderer is driven from outside: each frame is the scene changed,
// then the renderer's ordinary render.
#pragma once

#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace onlab {

enum class SweepParam { light_theta, light_phi, sigma, r };

struct Sweep {
    SweepParam param;
    double from, to;
    int frames;
};

// "light-theta=0:85:18", "light-phi=0:360:24", "sigma=0:1:11", "r=0:0.8:9". Throws UsageError
// naming --sweep and the bad part.
Sweep parse_sweep(const std::string& text);

// The swept value of frame k (of sweep.frames, k from 0): FROM at the first, TO at the last.
double sweep_value(const Sweep& sweep, int k);

// The scene of frame k: the parameter set (a roughness sweep draws one column, at the value), the
// caption naming the frame and the value with its unit.
GridScene sweep_frame(const GridScene& scene, const Sweep& sweep, int k);

// Where frame k goes: `out` itself for a .gif (every frame in one file), else `out`'s file name
// with its printf number (frames/f-%03d.png) filled with k. Throws UsageError naming --out
// unless `out` is one of the two.
bool sweep_is_gif(const std::filesystem::path& out);
std::filesystem::path sweep_frame_path(const std::filesystem::path& out, int k);

} // namespace onlab
