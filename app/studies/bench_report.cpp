// The benchmark's report: its Markdown table and its JSON.
#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/format.h"
#include "studies/bench.h"
#include "studies/sign_test_json.h"

namespace onlab {

namespace {

// What a table cell holds in place of a figure the frames cannot show, or one never measured.
constexpr const char* kNotMeasurable = "not measurable at this size";
constexpr const char* kNotMeasured = "-";

std::string shading_cell(const std::optional<double>& ms)
{
    return ms ? format_text("%.2f", *ms) : kNotMeasurable;
}

// The cells of an error figure: its max, and its RMS if asked.
std::string error_cells(const std::optional<ErrorFigures>& e, bool with_rms)
{
    if (!e)
        return with_rms ? std::string(kNotMeasured) + " | " + kNotMeasured : kNotMeasured;
    return format_text("%.3g", e->max) + (with_rms ? " | " + format_text("%.3g", e->rms) : "");
}

std::string markdown_row(const BenchRow& row)
{
    // A user model's program is its own in either design: the switch holds no user code.
    const char* design =
        row.model.is_user() ? " [uniform switch: its own program]" : " [uniform switch]";
    return "| " + row.model.name() + (row.uniform_switch ? design : "") +
           (row.geometry == Geometry::mesh ? " [mesh]" : "") + " | " +
           format_text("%.2f", row.ms_median) + " | " + format_text("%.2f", row.ms_min) + " | " +
           format_text("%.2f", row.ms_max) + " | " + format_text("%.2f", row.ratio_to_lambert) +
           " | " + shading_cell(row.shading_ms) + " | " +
           shading_cell(row.shading_ratio_to_lambert) + " | " +
           error_cells(row.grid_vs_on_full, true) + " | " + error_cells(row.grid_vs_own, true) +
           " | " + error_cells(row.frame_vs_on_full, true) + " | " +
           error_cells(row.frame_vs_own, false) + " | " +
           (row.instructions ? std::to_string(*row.instructions) : kNotMeasured) + " |\n";
}

// The row of `model` through `geometry` and the main dispatch, if timed.
const BenchRow* find_row(const BenchReport& r, const Model& model, Geometry geometry)
{
    for (const BenchRow& row : r.rows)
        if (!row.uniform_switch && row.geometry == geometry && row.model == model)
            return &row;
    return nullptr;
}

// Each model's frame through the old path against the new, and the floor's share of on-full.
void geometry_table(std::ostringstream& s, const BenchReport& r)
{
    const Model unlit{ModelId::unlit}, on_full{ModelId::on_full};
    s << "\nThe mesh (the earlier renderer) against the impostors, frame by frame in the "
         "same run:\n\n| model | mesh ms | impostor ms | mesh / impostor |\n|---|---|---|---|\n";
    for (const BenchRow& row : r.rows) {
        const BenchRow* mesh = find_row(r, row.model, Geometry::mesh);
        if (row.uniform_switch || row.geometry != Geometry::impostor || !mesh)
            continue;
        s << "| " << row.model.name() << " | " << format_text("%.2f", mesh->ms_median) << " | "
          << format_text("%.2f", row.ms_median) << " | "
          << format_text("%.2f", mesh->ms_median / row.ms_median) << " |\n";
    }
    for (Geometry g : {Geometry::impostor, Geometry::mesh}) {
        const BenchRow *floor = find_row(r, unlit, g), *full = find_row(r, on_full, g);
        if (floor && full)
            s << "\nThe `unlit` floor through the " << (g == Geometry::mesh ? "mesh" : "impostors")
              << ": " << format_text("%.0f", 100 * floor->ms_median / full->ms_median)
              << "% of an `on-full` frame.\n";
    }
}

// Each row's frame against the 16x-supersampled CPU reference.
void quality_table(std::ostringstream& s, const BenchReport& r)
{
    s << "\nImage quality: each frame against the same scene rendered on the CPU with 16 "
         "subsamples a pixel, each the double reference at its exact normal; |difference| in "
         "radiance (E0 = pi) over every pixel a sphere reaches, and over the silhouette pixels "
         "(centre within a pixel of a rim):\n\n| model | geometry | max | RMS | silhouette max | "
         "silhouette RMS | pixels | silhouette pixels |\n|---|---|---|---|---|---|---|---|\n";
    for (const BenchRow& row : r.rows) {
        if (!row.vs_supersampled)
            continue;
        const ImageError& e = *row.vs_supersampled;
        s << "| " << row.model.name() << " | "
          << (row.geometry == Geometry::mesh ? "mesh" : "impostor") << " | "
          << format_text("%.3g", e.max) << " | " << format_text("%.3g", e.rms) << " | "
          << format_text("%.3g", e.silhouette_max) << " | " << format_text("%.3g", e.silhouette_rms)
          << " | " << e.pixels << " | " << e.silhouette_pixels << " |\n";
    }
}

} // namespace

std::string bench_markdown(const BenchReport& r)
{
    std::ostringstream s;
    s << "Renderer: " << r.renderer << "; " << r.cpus
      << " CPUs; LP_NUM_THREADS=" << (r.lp_num_threads.empty() ? "(default)" : r.lp_num_threads)
      << "; " << r.width << "x" << r.height << ", " << r.grid_rows * r.grid_columns
      << " spheres of one model, " << r.geometry << "; " << r.frames
      << " timed frames per model, interleaved, after " << r.warmup << " warm-up frames; "
      << r.dispatch << "; " << format_text("%.0f", r.window.page_faults_per_frame)
      << " page faults per timed frame.\n\n"
      << "Errors in pi Lr/(rho E0): against the double `on-full` and against the model's own "
         "double reference (isolates float and table error), over the dense angle grid (371 800 "
         "points, grazing included) and over the benchmark frame's pixels.\n\n"
      << "\"shading ms\" is the median above the `unlit` floor (a constant colour through the same "
         "geometry and framebuffer): the model's own cost. \""
      << kNotMeasurable
      << "\": the model's frames were not slower than the floor's beside them often enough to "
         "tell its shading from the floor's frame-to-frame noise (sign test over the interleaved "
         "pairs at the 5% level; fewer than 6 frames can never show it): more frames or a larger "
         "size may. \""
      << kNotMeasured
      << "\": not measured (the frame pass reads back the main design only; a user model, "
         "file:PATH, has no double reference of its own and no CPU frame).\n\n"
      << "| model | ms median | min | max | x lambert | shading ms | shading x lambert | grid vs "
         "on-full max | RMS | grid vs own max | RMS | frame vs on-full max | RMS | frame vs own "
         "max | SPIR-V instructions |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BenchRow& row : r.rows)
        s << markdown_row(row);
    s << "\nWorst inputs (grid, against on-full):\n\n";
    for (const BenchRow& row : r.rows)
        if (!row.uniform_switch && row.grid_vs_on_full)
            s << "- " << row.model.name() << ": " << row.grid_vs_on_full->worst << "\n";
    if (std::any_of(r.rows.begin(), r.rows.end(),
                    [](const BenchRow& row) { return row.geometry == Geometry::mesh; }) &&
        std::any_of(r.rows.begin(), r.rows.end(),
                    [](const BenchRow& row) { return row.geometry == Geometry::impostor; }))
        geometry_table(s, r);
    quality_table(s, r);
    return s.str();
}

std::string row_label(const BenchRow& row)
{
    return row.model.name() + (row.uniform_switch ? " [uniform switch]" : "") +
           (row.geometry == Geometry::mesh ? " [mesh]" : "");
}

std::string bench_json(const BenchReport& r)
{
    using json = nlohmann::ordered_json;
    // null where not measured (or, for a shading figure, not measurable)
    const auto figures = [](const std::optional<ErrorFigures>& e) {
        return e ? json{{"max", e->max}, {"rms", e->rms}, {"worst", e->worst}, {"count", e->count}}
                 : json();
    };
    const auto value = [](const auto& v) { return v ? json(*v) : json(); };
    const auto quality = [](const std::optional<ImageError>& e) {
        return e ? json{{"max", e->max},
                        {"rms", e->rms},
                        {"silhouette_max", e->silhouette_max},
                        {"silhouette_rms", e->silhouette_rms},
                        {"pixels", e->pixels},
                        {"silhouette_pixels", e->silhouette_pixels}}
                 : json();
    };
    const auto max = [](const std::optional<ErrorFigures>& e) { return e ? json(e->max) : json(); };
    const auto rms = [](const std::optional<ErrorFigures>& e) { return e ? json(e->rms) : json(); };
    json models = json::array();
    for (const BenchRow& row : r.rows) {
        json against = json::object();
        for (size_t k = 0; k < row.against.size() && k < r.rows.size(); ++k)
            if (&r.rows[k] != &row)
                against[row_label(r.rows[k])] = sign_test_json(row.against[k]);
        models.push_back({{"name", row.model.name()},
                          {"label", row_label(row)},
                          {"dispatch", row.uniform_switch ? "uniform switch" : "per-model program"},
                          {"geometry", row.geometry == Geometry::mesh ? "mesh" : "impostor"},
                          {"ms_median", row.ms_median},
                          {"ms_min", row.ms_min},
                          {"ms_max", row.ms_max},
                          {"ratio_to_lambert", row.ratio_to_lambert},
                          {"shading_ms", value(row.shading_ms)},
                          {"shading_ratio_to_lambert", value(row.shading_ratio_to_lambert)},
                          {"shading_test", sign_test_json(row.shading_test)},
                          {"sign_tests", against},
                          {"err_vs_on_full_max", max(row.grid_vs_on_full)},
                          {"err_vs_on_full_rms", rms(row.grid_vs_on_full)},
                          {"err_vs_own_max", max(row.grid_vs_own)},
                          {"err_vs_own_rms", rms(row.grid_vs_own)},
                          {"instructions", value(row.instructions)},
                          {"grid_vs_on_full", figures(row.grid_vs_on_full)},
                          {"grid_vs_own", figures(row.grid_vs_own)},
                          {"frame_vs_on_full", figures(row.frame_vs_on_full)},
                          {"frame_vs_own", figures(row.frame_vs_own)},
                          {"vs_supersampled", quality(row.vs_supersampled)},
                          {"ms", row.ms}});
    }
    return json{{"renderer", r.renderer},
                {"cpus", r.cpus},
                {"lp_num_threads", r.lp_num_threads.empty() ? json() : json(r.lp_num_threads)},
                {"size", {r.width, r.height}},
                {"grid", {r.grid_rows, r.grid_columns}},
                {"frames", r.frames},
                {"warmup", r.warmup},
                {"samples", r.samples},
                {"dispatch", r.dispatch},
                {"geometry", r.geometry},
                {"drawn", r.drawn},
                {"primitive", r.primitive},
                {"page_faults_per_frame", r.window.page_faults_per_frame},
                {"units", "pi Lr/(rho E0)"},
                {"sign_test_level", SignTest::kLevel},
                {"models", models}}
               .dump(2) +
           "\n";
}

} // namespace onlab
