// `onlab bench --scaling`: frame time against resolution and against sphere count.
#pragma once

#include <string>
#include <vector>

#include "gl/shader_source.h"
#include "platform/headless.h"
#include "render/renderer.h"
#include "studies/timing.h"

namespace onlab {

// One thing timed in a row: a model as the renderer draws it, or on-full forced to points or to
// tiles ("on-full as points", "on-full as tiles").
struct ScalingTimes {
    std::string name;
    std::vector<double> ms; // every frame, in run order
    double median = 0;
};

// One frame size or sphere count, its items timed interleaved.
struct ScalingRow {
    int width = 0, height = 0, spheres = 0;
    double cell_px = 0;              // the grid's cell (against count)
    std::string drawn_as;            // RenderInfo::primitive of on-full's frame (against count)
    int segments = 0;                // the mesh's tessellation a sphere (against count, the mesh)
    int draws = 0;                   // draw calls of a frame (against count)
    double on_full_ratio = 0;        // on-full's frame against the first row's (against count)
    std::vector<ScalingTimes> items; // lambert, on-simple, on-full; then the forced ones, if any
    TimingWindow window;
};

struct ScalingReport {
    std::string renderer, framebuffer;
    int frames = 0, samples = 0;
    Geometry geometry = Geometry::impostor;
    double tile_cell_px = 0; // the renderer's, where it draws impostors
    std::vector<ScalingRow> resolution, sphere_count;
};

// Frame time against resolution (320x180 to 3840x2160, 24 spheres) and against sphere count
// (24 to 6144 at the same screen coverage, 1280x720) for lambert, on-simple and on-full, models
// interleaved. Progress on stderr.
ScalingReport run_scaling(const platform::HeadlessContext& context, const ShaderLibrary& library,
                          int frames, int samples, Geometry geometry = Geometry::impostor);

std::string scaling_markdown(const ScalingReport& report);
std::string scaling_json(const ScalingReport& report);

} // namespace onlab
