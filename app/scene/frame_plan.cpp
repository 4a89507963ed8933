// The frame's plan: the layout once, and everything the frame's readers take from it.
#include "scene/frame_plan.h"

#include <algorithm>
#include <sstream>

#include "lut/full_lut.h"

namespace onlab {

const char* format_name(TexelFormat f)
{
    switch (f) {
    case TexelFormat::r32f: return "R32F";
    case TexelFormat::r16f: return "R16F";
    case TexelFormat::rg32f: return "RG32F";
    case TexelFormat::rg16f: return "RG16F";
    case TexelFormat::rgba32f: return "RGBA32F";
    case TexelFormat::rgba16f: return "RGBA16F";
    }
    return "?";
}

size_t texel_bytes(TexelFormat f)
{
    switch (f) {
    case TexelFormat::r16f: return 2;
    case TexelFormat::r32f:
    case TexelFormat::rg16f: return 4;
    case TexelFormat::rg32f:
    case TexelFormat::rgba16f: return 8;
    case TexelFormat::rgba32f: return 16;
    }
    return 0;
}

size_t TableSpec::bytes() const
{
    const size_t n = size_t(size);
    return (kind == Kind::volume ? n * n * n : n * n) * texel_bytes(format);
}

bool TableSpec::operator==(const TableSpec& o) const
{
    return kind == o.kind && mapping == o.mapping && size == o.size && format == o.format &&
           nearest == o.nearest && sampler == o.sampler;
}

std::vector<TableSpec> product_tables(const std::vector<Model>& models, int lut_size)
{
    const auto any = [&](auto pred) { return std::any_of(models.begin(), models.end(), pred); };
    using Kind = TableSpec::Kind;
    std::vector<TableSpec> tables;
    if (any([](const Model& m) { return m.uses_onlab_lut(); }))
        tables.push_back({Kind::sin_tan, LutMapping::sqrt_centred, lut_size, TexelFormat::r32f,
                          false, "u_sin_tan_lut"});
    if (any([](const Model& m) { return m.uses_chapter_lut(); }))
        tables.push_back({Kind::sin_tan, LutMapping::chapter_offset, 512, TexelFormat::r32f, false,
                          "u_chapter_lut"});
    if (any([](const Model& m) { return m.uses_full_lut(); }))
        tables.push_back({Kind::full, LutMapping::sqrt_centred, kFullLutSize, TexelFormat::rgba32f,
                          false, "u_full_lut"});
    return tables;
}

std::vector<TableSpec> product_tables(const std::vector<SphereDraw>& spheres, int lut_size)
{
    std::vector<Model> models;
    for (const SphereDraw& d : spheres)
        if (std::find(models.begin(), models.end(), d.model) == models.end())
            models.push_back(d.model);
    return product_tables(models, lut_size);
}

namespace {

std::string join(const std::vector<double>& v)
{
    std::ostringstream s;
    for (size_t i = 0; i < v.size(); ++i)
        s << (i ? "," : "") << v[i];
    return s.str();
}

std::vector<ShadingRun> shading_runs(const std::vector<SphereDraw>& spheres)
{
    std::vector<ShadingRun> runs;
    for (size_t i = 0; i < spheres.size(); ++i) {
        const SphereDraw& d = spheres[i];
        if (runs.empty() || runs.back().model != d.model || runs.back().difference != d.difference)
            runs.push_back({d.model, d.difference, i, 0});
        ++runs.back().count;
    }
    return runs;
}

// The cells where the spheres are the grid's alone, each sphere's square (impostor.vert's,
// r + 1/2 from its centre) within its cell: what lets the renderer draw tiles.
std::optional<GridCells> separate_cells(const GridScene& scene, const GridCells& cells,
                                        const std::vector<SphereDraw>& spheres)
{
    if (!scene.grid || !scene.spheres.empty() || spheres.empty())
        return std::nullopt;
    // The spheres are the cells, in their order: a sphere's index is its cell's.
    const bool apart = 2 * (cells.radius_px() + 0.5) <= cells.cell_px &&
                       spheres.size() == size_t(cells.rows) * size_t(cells.columns);
    return apart ? std::optional<GridCells>(cells) : std::nullopt;
}

std::vector<DifferenceRow> difference_rows(const GridScene& scene, bool with_stats)
{
    std::vector<DifferenceRow> rows;
    for (int row : scene.difference_rows) {
        const bool seen = std::any_of(rows.begin(), rows.end(),
                                      [&](const DifferenceRow& r) { return r.row == row; });
        if (row < 0 || row >= int(scene.rows.size()) || seen)
            continue;
        rows.push_back(
            {row,
             "|" + scene.rows[size_t(row)].name() + " - " + scene.difference_reference.name() + "|",
             with_stats ? difference_stats(scene, row) : DifferenceStats{}});
    }
    std::sort(rows.begin(), rows.end(),
              [](const DifferenceRow& a, const DifferenceRow& b) { return a.row < b.row; });
    return rows;
}

} // namespace

FramePlan plan_frame(const GridScene& scene, const Frame& frame, const PlanOptions& options)
{
    FramePlan plan;
    plan.frame = frame;
    const bool has_grid = scene.grid && !scene.rows.empty() && !scene.sigmas.empty();
    const GridCells cells = grid_cells(scene, frame);
    const std::vector<SpherePlacement> grid =
        has_grid ? layout_cells(cells) : std::vector<SpherePlacement>{};
    plan.spheres = scene_draws(scene, frame, grid, options.with_texts);
    plan.runs = shading_runs(plan.spheres);
    plan.separate_cells = separate_cells(scene, cells, plan.spheres);
    plan.light = grid_light_direction(scene);
    plan.difference_reference = scene.difference_reference;
    plan.difference_scale = scene.difference_scale;
    plan.tables = product_tables(plan.spheres, scene.lut_size);
    plan.sigmas = scene.sigmas;
    plan.rho = scene.rho;
    plan.user_params = scene.user_params;
    if (options.with_texts) {
        plan.models_text = join_names(scene.rows);
        plan.sigmas_text = join(scene.sigmas);
        std::ostringstream light;
        light << "theta=" << scene.light_theta_deg << "deg phi=" << scene.light_phi_deg
              << "deg from the view axis";
        plan.light_text = light.str();
    }
    plan.roughness_unit = scene.roughness_unit;
    plan.caption = scene.caption;
    const bool stats = options.difference_stats || options.font;
    plan.difference_rows = difference_rows(scene, stats);
    if (options.font) {
        const auto stats_of = [&](int row) {
            for (const DifferenceRow& r : plan.difference_rows)
                if (r.row == row)
                    return r.stats;
            return difference_stats(scene, row); // a row the scene names twice or out of range
        };
        plan.labels = fit_labels(scene, frame, *options.font, stats_of, grid);
    }
    return plan;
}

} // namespace onlab
