// The scaling study: the benchmark frame at seven resolutions, then at five sphere counts.
#include "studies/scaling.h"

#include <cstdio>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/renderer.h"
#include "render/sphere_mesh.h"
#include "scene/layout.h"
#include "studies/timing.h"

namespace onlab {

namespace {

using json = nlohmann::ordered_json;

// Each model's rows x columns frame, `frames` interleaved repetitions: the medians, and every
// frame's time in run order (the JSON's "ms", from which a reader can judge the noise).
struct Timings {
    std::vector<double> median;
    json ms = json::object();
    TimingWindow window;
};

Timings time_models(Renderer& renderer, const std::vector<Model>& models, int rows, int columns,
                    int frames)
{
    std::vector<GridScene> scenes;
    for (const Model& m : models)
        scenes.push_back(bench_scene(m, rows, columns));
    std::vector<TimedDraw> items;
    for (const GridScene& scene : scenes)
        items.push_back({&renderer, &scene});
    Timings t;
    const std::vector<std::vector<double>> ms =
        time_interleaved(items, frames, kWarmupFrames, {}, &t.window);
    for (size_t m = 0; m < models.size(); ++m) {
        t.median.push_back(median(ms[m]));
        t.ms[models[m].name()] = ms[m];
    }
    return t;
}

// 24 spheres at every size; a renderer per size.
json against_resolution(const ShaderLibrary& library, const std::vector<Model>& models, int frames,
                        const RenderOptions& options, std::ostream& md)
{
    md << "| size | pixels | lambert | on-simple | on-full | lambert ns/pixel "
          "|\n|---|---|---|---|---|---|\n";
    const int sizes[][2] = {{320, 180},   {640, 360},   {960, 540},  {1280, 720},
                            {1920, 1080}, {2560, 1440}, {3840, 2160}};
    json resolution = json::array();
    for (const auto& size : sizes) {
        Renderer renderer(library, size[0], size[1], options);
        const Timings timings = time_models(renderer, models, 4, 6, frames);
        const std::vector<double>& t = timings.median;
        const double pixels = double(size[0]) * size[1];
        resolution.push_back({{"width", size[0]},
                              {"height", size[1]},
                              {"pixels", pixels},
                              {"lambert", t[0]},
                              {"on-simple", t[1]},
                              {"on-full", t[2]},
                              {"page_faults_per_frame", timings.window.page_faults_per_frame},
                              {"ms", timings.ms}});
        char buf[160];
        std::snprintf(buf, sizeof buf, "| %dx%d | %.0f | %.2f | %.2f | %.2f | %.2f |\n", size[0],
                      size[1], pixels, t[0], t[1], t[2], t[0] * 1e6 / pixels);
        md << buf;
        std::fprintf(stderr, "bench --scaling: %dx%d done\n", size[0], size[1]);
    }
    return resolution;
}

// 1280x720 throughout, the grid finer and its spheres smaller: the same screen coverage.
json against_count(const ShaderLibrary& library, const std::vector<Model>& models, int frames,
                   const RenderOptions& options, std::ostream& md)
{
    md << "| spheres | segments each | draws | lambert | on-simple | on-full | on-full x 24 "
          "spheres "
          "|\n|---|---|---|---|---|---|---|\n";
    Renderer renderer(library, 1280, 720, options);
    const bool mesh = options.geometry == Geometry::mesh;
    double first_on_full = 0;
    const int grids[][2] = {{4, 6}, {8, 12}, {16, 24}, {32, 48}, {64, 96}};
    json count = json::array();
    for (const auto& g : grids) {
        const Timings timings = time_models(renderer, models, g[0], g[1], frames);
        const std::vector<double>& t = timings.median;
        // The mesh's tessellation, and its draws: one a sphere; the impostors' one a frame.
        const int segments =
            mesh ? sphere_segments_for_radius(layout_grid(g[0], g[1], 1280, 720).front().radius_px)
                 : 0;
        const int draws = mesh ? g[0] * g[1] : 1;
        if (first_on_full == 0)
            first_on_full = t[2];
        count.push_back({{"spheres", g[0] * g[1]},
                         {"segments", segments},
                         {"draws", draws},
                         {"on_full_ratio_to_24", t[2] / first_on_full},
                         {"lambert", t[0]},
                         {"on-simple", t[1]},
                         {"on-full", t[2]},
                         {"page_faults_per_frame", timings.window.page_faults_per_frame},
                         {"ms", timings.ms}});
        char buf[160];
        std::snprintf(buf, sizeof buf, "| %d | %s | %d | %.2f | %.2f | %.2f | %.2f |\n",
                      g[0] * g[1], mesh ? std::to_string(segments).c_str() : "- (impostor)", draws,
                      t[0], t[1], t[2], t[2] / first_on_full);
        md << buf;
        std::fprintf(stderr, "bench --scaling: %d spheres done\n", g[0] * g[1]);
    }
    return count;
}

} // namespace

std::pair<std::string, std::string> run_scaling(const platform::HeadlessContext& context,
                                                const ShaderLibrary& library, int frames,
                                                int samples, Geometry geometry)
{
    RenderOptions options{Dispatch::per_model, samples, false};
    options.geometry = geometry;
    options.color_format = GL_RGBA16F; // the impostors': bench's default, the PNG path
    const std::string framebuffer =
        geometry == Geometry::mesh
            ? "tessellated mesh, one draw per sphere, RGBA32F, " + std::to_string(samples) +
                  "x MSAA"
            : std::string(
                  "impostor points (quads for spheres wider than the largest point), one "
                  "instanced draw, analytic coverage, 1 sample RGBA16F");
    const std::vector<Model> models = parse_model_list("lambert,on-simple,on-full");
    std::ostringstream md;
    md << "Frame time (ms, median of " << frames << " after " << kWarmupFrames
       << " warm-up frames, models interleaved; " << framebuffer << "; " << context.description()
       << "). The frames and their timing are `onlab bench`'s (its scene, timing loop and "
          "warm-up), so the 1280x720 rows time the bench's frame. Each table is its own stretch "
          "of time, though, and on a shared machine a frame time is the machine's state too: "
          "llvmpipe splits every frame over its threads, one a CPU, and a neighbour that takes a "
          "CPU can double it. Compare the models within a row; compare a figure here with the "
          "bench's only across runs on a quiet machine, and as a ratio if at all.\n\n"
          "### Against resolution (24 spheres)\n\n";
    const json resolution = against_resolution(library, models, frames, options, md);
    md << "\n### Against sphere count (1280x720, the same screen coverage)\n\n";
    const json count = against_count(library, models, frames, options, md);
    json out{{"renderer", context.description()},
             {"frames", frames},
             {"samples", geometry == Geometry::mesh ? samples : 1},
             {"geometry", geometry == Geometry::mesh ? "mesh" : "impostor"},
             {"resolution", resolution},
             {"sphere_count", count}};
    out["warmup"] = kWarmupFrames;
    return {md.str(), out.dump(2) + "\n"};
}

} // namespace onlab
