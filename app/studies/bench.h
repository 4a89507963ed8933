// `onlab bench`: the speed/accuracy trade of every model, measured side by side in one run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "brdf/models.h"
#include "gl/shader_source.h"
#include "platform/headless.h"
#include "render/renderer.h"
#include "studies/supersample.h"
#include "studies/timing.h"

namespace onlab {

struct BenchOptions {
    int width = 1280, height = 720;
    int frames = 30, warmup = kWarmupFrames;
    int rows = 4, columns = 6; // the grid of spheres, each model's frame (scripts/instructions)
    std::vector<Model> models; // timed and measured; lambert and unlit are added if missing
    Dispatch dispatch = Dispatch::per_model;
    bool also_uniform_switch = false; // time every model through the chapter's design as well
    bool timing_only = false; // skip the accuracy and SPIR-V passes (the error table's costs)
    int samples = 4; // the mesh geometry's MSAA; 1 leaves less fixed cost around the shading
    Geometry geometry = Geometry::impostor;
    GLenum color_format = GL_RGBA16F; // the impostors': the PNG and window path's (RGBA32F: EXR's)
    // Time every model through the mesh (the earlier renderer) as well, and measure both
    // geometries against the supersampled frame.
    bool also_mesh = false;
    // User models (file:PATH rows): their @param values. Such a row has no double reference of
    // its own: its "own" and supersampled figures stay empty; its error against on-full comes
    // from the GL evaluator (grid) and the read-back frame, its SPIR-V from its own program.
    UserParams user_params;
    UserLimits user_limits;
};

struct ErrorFigures {
    double max = 0, rms = 0;
    std::string worst; // the inputs of the worst case
    size_t count = 0;  // the points (or pixels) measured
};

struct BenchRow {
    Model model;
    bool uniform_switch = false; // timed through the chapter's one-program design
    Geometry geometry = Geometry::impostor;
    std::vector<double> ms; // every timed frame, in run order
    double ms_median = 0, ms_min = 0, ms_max = 0, ratio_to_lambert = 0; // lambert: per-model
    // The shading's own cost: the median above the unlit floor's, and its ratio to lambert's.
    // Empty where the frames cannot show it: the row was not slower than the floor beyond the
    // floor's frame-to-frame noise (`shading_test`, frame by frame against the floor). The floor's
    // own is 0 by definition.
    std::optional<double> shading_ms, shading_ratio_to_lambert;
    SignTest shading_test;
    // This row's frames against every row's of the run (all are interleaved), in the rows' order:
    // the differences a reader of the report may judge, each judged here.
    std::vector<SignTest> against;
    // In pi Lr/(rho E0). "grid": the dense angle grid (onlab compare's), through the GLSL;
    // "frame": every pixel of the benchmark frame, read back as float, against the reference at
    // the normal and sigma that pixel was shaded with (for the main design only). Empty where not
    // measured: timing_only, and the frame figures of the also_uniform_switch rows.
    std::optional<ErrorFigures> grid_vs_on_full, grid_vs_own, frame_vs_on_full, frame_vs_own;
    std::optional<int> instructions; // SPIR-V after spirv-opt -O, if glslang and spirv-tools exist
    // The frame as drawn (per-model programs) against the 16x-supersampled CPU reference, in
    // radiance (E0 = pi); measured for the rows of the main dispatch, unless timing_only.
    std::optional<ImageError> vs_supersampled;
};

struct BenchReport {
    std::string renderer;
    int cpus = 0;
    std::string lp_num_threads; // as set in the environment, or "" (llvmpipe's default)
    int width = 0, height = 0, frames = 0, warmup = 0, samples = 0;
    int grid_rows = 0, grid_columns = 0; // the spheres of each model's frame
    std::string dispatch, geometry;      // the main rows' geometry, and the mesh's too if compared
    std::string drawn;                   // how the main renderer drew the first model's frame
    std::string primitive;               // of that: RenderInfo::primitive
    TimingWindow window;                 // the timed frames' page faults
    std::vector<BenchRow> rows;
};

// Progress goes to stderr, one line per model per phase.
// How a geometry is described in the report.
std::string geometry_name(Geometry g, int samples, GLenum color_format);

BenchReport run_bench(const platform::HeadlessContext& context, const ShaderLibrary& library,
                      const BenchOptions& options);

// How a row is named in the report: its model, and " [uniform switch]", " [mesh]" where it is so.
std::string row_label(const BenchRow& row);

std::string bench_markdown(const BenchReport& report);
std::string bench_json(const BenchReport& report);

} // namespace onlab
