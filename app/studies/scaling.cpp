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
#include "studies/sign_test_json.h"
#include "studies/timing.h"

namespace onlab {

namespace {

// The models timed, in the tables' column order, and each one's place; on-full's is the one timed
// again forced to points and to tiles, and its frame the ratio to 24 spheres.
constexpr const char* kModels = "lambert,on-simple,on-full";
constexpr size_t kLambert = 0, kOnSimple = 1, kOnFull = 2;

using json = nlohmann::ordered_json;

// The items of `names`, drawn by `items`, timed interleaved into `row`.
void time_row(const std::vector<TimedDraw>& items, const std::vector<std::string>& names,
              int frames, ScalingRow& row)
{
    const std::vector<std::vector<double>> ms =
        time_interleaved(items, frames, kWarmupFrames, {}, &row.window);
    for (size_t k = 0; k < items.size(); ++k)
        row.items.push_back({names[k], ms[k], median(ms[k])});
}

std::vector<std::string> model_names(const std::vector<Model>& models)
{
    std::vector<std::string> names;
    for (const Model& m : models)
        names.push_back(m.name());
    return names;
}

// 24 spheres at every size; a renderer per size.
std::vector<ScalingRow> against_resolution(const ShaderLibrary& library,
                                           const std::vector<Model>& models, int frames,
                                           const RenderOptions& options)
{
    const int sizes[][2] = {{320, 180},   {640, 360},   {960, 540},  {1280, 720},
                            {1920, 1080}, {2560, 1440}, {3840, 2160}};
    std::vector<ScalingRow> rows;
    for (const auto& size : sizes) {
        Renderer renderer(library, size[0], size[1], options);
        std::vector<GridScene> scenes;
        for (const Model& m : models)
            scenes.push_back(bench_scene(m, 4, 6));
        std::vector<TimedDraw> items;
        for (const GridScene& scene : scenes)
            items.push_back({&renderer, &scene});
        ScalingRow row;
        row.width = size[0];
        row.height = size[1];
        row.spheres = 24;
        time_row(items, model_names(models), frames, row);
        rows.push_back(std::move(row));
        std::fprintf(stderr, "bench --scaling: %dx%d done\n", size[0], size[1]);
    }
    return rows;
}

// 1280x720 throughout, the grid finer and its spheres smaller: the same screen coverage. The
// models as the renderer draws them; and for the impostors on-full twice more, its spheres forced
// to points (or quads) and to tiles, timed in the same interleaving: the crossover that sets
// RenderOptions::tile_cell_px.
std::vector<ScalingRow> against_count(const ShaderLibrary& library,
                                      const std::vector<Model>& models, int frames,
                                      const RenderOptions& options)
{
    const bool mesh = options.geometry == Geometry::mesh;
    Renderer renderer(library, 1280, 720, options);
    std::optional<Renderer> as_points, as_tiles; // the impostors'
    if (!mesh) {
        RenderOptions points = options, tiles = options;
        points.tile_cell_px = 0;
        tiles.tile_cell_px = 1e9;
        as_points.emplace(library, 1280, 720, points);
        as_tiles.emplace(library, 1280, 720, tiles);
    }
    std::vector<std::string> names = model_names(models);
    if (!mesh)
        names.insert(names.end(), {"on-full as points", "on-full as tiles"});
    const int grids[][2] = {{4, 6}, {8, 12}, {16, 24}, {32, 48}, {64, 96}};
    std::vector<ScalingRow> rows;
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
        ScalingRow row;
        row.width = 1280;
        row.height = 720;
        row.spheres = g[0] * g[1];
        time_row(items, names, frames, row);
        const GridCells cells = grid_cells(g[0], g[1], 1280, 720);
        row.cell_px = cells.cell_px;
        RenderInfo info; // after the timing
        renderer.draw(on_full, &info);
        row.drawn_as = info.primitive;
        // The mesh's tessellation, and its draws: one a sphere; the impostors' one a program run
        // (or a rectangle of its cells, as tiles).
        row.segments = mesh ? sphere_segments_for_radius(cells.radius_px()) : 0;
        row.draws = mesh ? row.spheres : 1;
        row.on_full_ratio =
            row.items[kOnFull].median / (rows.empty() ? row : rows[0]).items[kOnFull].median;
        rows.push_back(std::move(row));
        std::fprintf(stderr, "bench --scaling: %d spheres done\n", g[0] * g[1]);
    }
    return rows;
}

std::string cells(const char* format, double a, double b = 0, double c = 0, double d = 0)
{
    char buf[160];
    std::snprintf(buf, sizeof buf, format, a, b, c, d);
    return buf;
}

void resolution_table(std::ostream& md, const std::vector<ScalingRow>& rows)
{
    md << "| size | pixels | lambert | on-simple | on-full | lambert ns/pixel "
          "|\n|---|---|---|---|---|---|\n";
    for (const ScalingRow& r : rows) {
        const double pixels = double(r.width) * r.height;
        const double lambert = r.items[kLambert].median;
        md << "| " << r.width << "x" << r.height << " | " << cells("%.0f", pixels) << " | "
           << cells("%.2f | %.2f | %.2f", lambert, r.items[kOnSimple].median,
                    r.items[kOnFull].median)
           << " | " << cells("%.2f", lambert * 1e6 / pixels) << " |\n";
    }
}

void count_table(std::ostream& md, const std::vector<ScalingRow>& rows, bool mesh)
{
    md << "| spheres | cell px | drawn as | draws | lambert | on-simple | on-full | on-full x 24 "
          "spheres |"
       << (mesh ? "" : " on-full as points | as tiles |") << "\n|---|---|---|---|---|---|---|---|"
       << (mesh ? "" : "---|---|") << "\n";
    for (const ScalingRow& r : rows) {
        md << "| " << r.spheres << " | " << cells("%.2f", r.cell_px) << " | "
           << (mesh ? std::to_string(r.segments) + " segments each" : r.drawn_as) << " | "
           << r.draws << " | "
           << cells("%.2f | %.2f | %.2f | %.2f", r.items[kLambert].median,
                    r.items[kOnSimple].median, r.items[kOnFull].median, r.on_full_ratio)
           << " |";
        if (!mesh) // timed after the models
            md << " " << cells("%.2f | %.2f", r.items[3].median, r.items[4].median) << " |";
        md << "\n";
    }
}

// The row's medians by name, its frames ("ms"), each item's sign test against every other's,
// and the spread of on-full's frame over lambert's beside it.
void timing_fields(json& out, const ScalingRow& r)
{
    json ms = json::object(), tests = json::object();
    for (const ScalingTimes& a : r.items) {
        ms[a.name] = a.ms;
        json against = json::object();
        for (const ScalingTimes& b : r.items)
            if (&a != &b)
                against[b.name] = sign_test_json(sign_test(a.ms, b.ms));
        tests[a.name] = against;
    }
    std::vector<double> ratios;
    const std::vector<double>&full = r.items[kOnFull].ms, &lambert = r.items[kLambert].ms;
    for (size_t k = 0; k < full.size() && k < lambert.size(); ++k)
        ratios.push_back(full[k] / lambert[k]);
    out["sign_tests"] = tests;
    out["on_full_x_lambert_iqr"] = interquartile_range(ratios);
    out["ms"] = ms;
}

json resolution_json(const ScalingRow& r)
{
    json row{{"width", r.width},
             {"height", r.height},
             {"pixels", double(r.width) * r.height},
             {"lambert", r.items[kLambert].median},
             {"on-simple", r.items[kOnSimple].median},
             {"on-full", r.items[kOnFull].median},
             {"page_faults_per_frame", r.window.page_faults_per_frame}};
    timing_fields(row, r);
    return row;
}

json count_json(const ScalingRow& r)
{
    json row{{"spheres", r.spheres},
             {"cell_px", r.cell_px},
             {"drawn_as", r.drawn_as},
             {"segments", r.segments},
             {"draws", r.draws},
             {"on_full_ratio_to_24", r.on_full_ratio},
             {"page_faults_per_frame", r.window.page_faults_per_frame}};
    for (const ScalingTimes& t : r.items)
        row[t.name] = t.median;
    timing_fields(row, r);
    return row;
}

} // namespace

ScalingReport run_scaling(const platform::HeadlessContext& context, const ShaderLibrary& library,
                          int frames, int samples, Geometry geometry)
{
    RenderOptions options{Dispatch::per_model, samples, false};
    options.geometry = geometry;
    options.color_format = GL_RGBA16F; // the impostors': bench's default, the PNG path
    ScalingReport report;
    report.renderer = context.description();
    report.frames = frames;
    report.samples = geometry == Geometry::mesh ? samples : 1;
    report.geometry = geometry;
    report.tile_cell_px = RenderOptions{}.tile_cell_px;
    report.framebuffer =
        geometry == Geometry::mesh
            ? "tessellated mesh, one draw per sphere, RGBA32F, " + std::to_string(samples) +
                  "x MSAA"
            : "impostors: points, one instanced draw (quads for spheres wider than the "
              "largest point; tiles, one triangle per rectangle of cells, where the grid's cells "
              "are at most " +
                  format_number(report.tile_cell_px) + " px), analytic coverage, 1 sample RGBA16F";
    const std::vector<Model> models = parse_model_list(kModels);
    if (models[kLambert].name() != "lambert" || models[kOnSimple].name() != "on-simple" ||
        models[kOnFull].name() != "on-full")
        throw std::logic_error("scaling: kModels is not the tables' columns in their order");
    report.resolution = against_resolution(library, models, frames, options);
    report.sphere_count = against_count(library, models, frames, options);
    return report;
}

std::string scaling_markdown(const ScalingReport& r)
{
    std::ostringstream md;
    md << "Frame time (ms, median of " << r.frames << " after " << kWarmupFrames
       << " warm-up frames, models interleaved; " << r.framebuffer << "; " << r.renderer
       << "). The frames and their timing are `onlab bench`'s (its scene, timing loop and "
          "warm-up), so the 1280x720 rows time the bench's frame. Each table is its own stretch "
          "of time, though, and on a shared machine a frame time is the machine's state too: "
          "llvmpipe splits every frame over its threads, one a CPU, and a neighbour that takes a "
          "CPU can double it. Compare the models within a row; compare a figure here with the "
          "bench's only across runs on a quiet machine, and as a ratio if at all.\n\n"
          "### Against resolution (24 spheres)\n\n";
    resolution_table(md, r.resolution);
    md << "\n### Against sphere count (1280x720, the same screen coverage)\n\n";
    count_table(md, r.sphere_count, r.geometry == Geometry::mesh);
    return md.str();
}

std::string scaling_json(const ScalingReport& r)
{
    const bool mesh = r.geometry == Geometry::mesh;
    json resolution = json::array(), count = json::array();
    for (const ScalingRow& row : r.resolution)
        resolution.push_back(resolution_json(row));
    for (const ScalingRow& row : r.sphere_count)
        count.push_back(count_json(row));
    json out{{"renderer", r.renderer},
             {"frames", r.frames},
             {"samples", r.samples},
             {"geometry", mesh ? "mesh" : "impostor"},
             {"sign_test_level", SignTest::kLevel},
             {"resolution", resolution},
             {"sphere_count", count}};
    if (!mesh)
        out["tile_cell_px"] = r.tile_cell_px;
    out["warmup"] = kWarmupFrames;
    return out.dump(2) + "\n";
}

} // namespace onlab
