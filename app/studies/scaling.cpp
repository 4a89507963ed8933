// The scaling study: the benchmark frame at seven resolutions, then at five sphere counts.
#include "studies/scaling.h"

#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/format.h"
#include "base/parse.h"
#include "render/renderer.h"
#include "render/sphere_mesh.h"
#include "scene/layout.h"
#include "studies/timing.h"

namespace onlab {

namespace {

// The models timed, in the tables' column order, and each one's place; on-full's is the one timed
// again forced to points and to tiles, and its frame the ratio to 24 spheres.
constexpr const char* kModels = "lambert,on-simple,on-full";
constexpr size_t kLambert = 0, kOnSimple = 1, kOnFull = 2;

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
                              {"lambert", t[kLambert]},
                              {"on-simple", t[kOnSimple]},
                              {"on-full", t[kOnFull]},
                              {"page_faults_per_frame", timings.window.page_faults_per_frame},
                              {"ms", timings.ms}});
        char buf[160];
        std::snprintf(buf, sizeof buf, "| %dx%d | %.0f | %.2f | %.2f | %.2f | %.2f |\n", size[0],
                      size[1], pixels, t[kLambert], t[kOnSimple], t[kOnFull],
                      t[kLambert] * 1e6 / pixels);
        md << buf;
        std::fprintf(stderr, "bench --scaling: %dx%d done\n", size[0], size[1]);
    }
    return resolution;
}

// 1280x720 throughout, the grid finer and its spheres smaller: the same screen coverage. The
// models as the renderer draws them; and for the impostors on-full twice more, its spheres forced
// to points (or quads) and to tiles, timed in the same interleaving: the crossover that sets
// RenderOptions::tile_cell_px.
json against_count(const ShaderLibrary& library, const std::vector<Model>& models, int frames,
                   const RenderOptions& options, std::ostream& md)
{
    const bool mesh = options.geometry == Geometry::mesh;
    md << "| spheres | cell px | drawn as | draws | lambert | on-simple | on-full | on-full x 24 "
          "spheres |"
       << (mesh ? "" : " on-full as points | as tiles |") << "\n|---|---|---|---|---|---|---|---|"
       << (mesh ? "" : "---|---|") << "\n";
    Renderer renderer(library, 1280, 720, options);
    std::optional<Renderer> as_points, as_tiles; // the impostors'
    if (!mesh) {
        RenderOptions points = options, tiles = options;
        points.tile_cell_px = 0;
        tiles.tile_cell_px = 1e9;
        as_points.emplace(library, 1280, 720, points);
        as_tiles.emplace(library, 1280, 720, tiles);
    }
    double first_on_full = 0;
    const int grids[][2] = {{4, 6}, {8, 12}, {16, 24}, {32, 48}, {64, 96}};
    json count = json::array();
    for (const auto& g : grids) {
        std::vector<GridScene> scenes;
        for (const Model& m : models)
            scenes.push_back(bench_scene(m, g[0], g[1]));
        std::vector<TimedDraw> items;
        for (const GridScene& scene : scenes)
            items.push_back({&renderer, &scene});
        const GridScene& on_full = scenes[kOnFull];
        if (!mesh)
            items.insert(items.end(), {{&*as_points, &on_full}, {&*as_tiles, &on_full}});
        TimingWindow window;
        const std::vector<std::vector<double>> ms =
            time_interleaved(items, frames, kWarmupFrames, {}, &window);
        std::vector<double> t;
        for (const std::vector<double>& m : ms)
            t.push_back(median(m));
        const GridCells cells = grid_cells(g[0], g[1], 1280, 720);
        RenderInfo info; // after the timing
        renderer.draw(on_full, &info);
        const std::string& drawn = info.primitive;
        // The mesh's tessellation, and its draws: one a sphere; the impostors' one a program run
        // (or a rectangle of its cells, as tiles).
        const int segments = mesh ? sphere_segments_for_radius(cells.radius_px()) : 0;
        const int draws = mesh ? g[0] * g[1] : 1;
        if (first_on_full == 0)
            first_on_full = t[kOnFull];
        json row{{"spheres", g[0] * g[1]},
                 {"cell_px", cells.cell_px},
                 {"drawn_as", drawn},
                 {"segments", segments},
                 {"draws", draws},
                 {"on_full_ratio_to_24", t[kOnFull] / first_on_full},
                 {"page_faults_per_frame", window.page_faults_per_frame}};
        json row_ms = json::object();
        for (size_t m = 0; m < models.size(); ++m) {
            row[models[m].name()] = t[m];
            row_ms[models[m].name()] = ms[m];
        }
        char buf[200];
        std::snprintf(buf, sizeof buf, "| %d | %.2f | %s | %d | %.2f | %.2f | %.2f | %.2f |",
                      g[0] * g[1], cells.cell_px,
                      mesh ? (std::to_string(segments) + " segments each").c_str() : drawn.c_str(),
                      draws, t[kLambert], t[kOnSimple], t[kOnFull], t[kOnFull] / first_on_full);
        md << buf;
        if (!mesh) { // timed after the models
            const size_t forced = models.size();
            row["on-full as points"] = t[forced];
            row["on-full as tiles"] = t[forced + 1];
            row_ms["on-full as points"] = ms[forced];
            row_ms["on-full as tiles"] = ms[forced + 1];
            std::snprintf(buf, sizeof buf, " %.2f | %.2f |", t[forced], t[forced + 1]);
            md << buf;
        }
        md << "\n";
        row["ms"] = row_ms;
        count.push_back(row);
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
            : "impostors: points, one instanced draw (quads for spheres wider than the "
              "largest point; tiles, one triangle per rectangle of cells, where the grid's cells "
              "are at most " +
                  format_number(RenderOptions{}.tile_cell_px) +
                  " px), analytic coverage, 1 sample RGBA16F";
    const std::vector<Model> models = parse_model_list(kModels);
    if (models[kLambert].name() != "lambert" || models[kOnSimple].name() != "on-simple" ||
        models[kOnFull].name() != "on-full")
        throw std::logic_error("scaling: kModels is not the tables' columns in their order");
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
    if (geometry == Geometry::impostor)
        out["tile_cell_px"] = RenderOptions{}.tile_cell_px;
    out["warmup"] = kWarmupFrames;
    return {md.str(), out.dump(2) + "\n"};
}

} // namespace onlab
