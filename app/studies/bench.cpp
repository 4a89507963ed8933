// The benchmark: interleaved timing, accuracy in the same run, compiled size.
#include "studies/bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "brdf/probes.h"
#include "brdf/angle_grid.h"
#include "platform/headless.h"
#include "render/eval_gl.h"

namespace fs = std::filesystem;

namespace onlab {

namespace {

// The benchmark frame: every sphere one model, sigma varying across the columns.
GridScene bench_scene(const Model& model)
{
    GridScene scene;
    scene.rows.assign(4, model);
    scene.sigmas = {0.1, 0.3, 0.5, 0.7, 0.9, 1.1};
    return scene;
}

struct Accumulator {
    double max = -1, sum_sq = 0;
    size_t count = 0, worst = 0; // worst: the index of the worst case, described at the end
    void add(double e, size_t where)
    {
        sum_sq += e * e;
        ++count;
        if (e > max) {
            max = e;
            worst = where;
        }
    }
    template <typename Describe> ErrorFigures figures(Describe describe) const
    {
        return {std::max(max, 0.0), count ? std::sqrt(sum_sq / count) : 0.0,
                count ? describe(worst) : std::string(), count};
    }
};

std::string angles_text(const Angles& a)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, "theta_i=%.4g theta_r=%.4g phi=%.4g sigma=%.3g rho=%.2g",
                  a.theta_i, a.theta_r, a.phi, a.sigma, a.rho);
    return buf;
}

bool have_tool(const char* name)
{
    return std::system((std::string("command -v ") + name + " >/dev/null 2>&1").c_str()) == 0;
}

} // namespace

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::optional<int> spirv_instruction_count(const ShaderLibrary& library, const Model& model,
                                           bool uniform_switch)
{
    static const bool tools =
        have_tool("glslangValidator") && have_tool("spirv-opt") && have_tool("spirv-dis");
    if (!tools)
        return std::nullopt;
    std::vector<std::string> defines = {std::string("ONLAB_USE_LUT ") + (model.lut ? "1" : "0")};
    if (!uniform_switch)
        defines.push_back("ONLAB_MODEL " + std::to_string(int(model.id)));
    const ExpandedSource source = library.load("sphere.frag", defines);
    const fs::path dir =
        fs::temp_directory_path() / ("onlab-spirv-" + std::to_string(getpid()) + "-" +
                                     model.name() + (uniform_switch ? "-uniform" : ""));
    fs::create_directories(dir);
    std::ofstream(dir / "s.frag") << source.text;
    const std::string d = "'" + dir.string() + "'";
    const std::string cmd =
        "glslangValidator -G -S frag --auto-map-locations --auto-map-bindings -o " + d + "/s.spv " +
        d + "/s.frag >/dev/null 2>&1 && spirv-opt -O " + d + "/s.spv -o " + d +
        "/o.spv && spirv-dis " + d + "/o.spv -o " + d + "/o.txt";
    std::optional<int> count;
    if (std::system(cmd.c_str()) == 0) {
        std::ifstream in(dir / "o.txt");
        int n = 0;
        bool in_function = false;
        for (std::string line; std::getline(in, line);) {
            if (line.find("OpFunction ") != std::string::npos)
                in_function = true;
            if (in_function && line.find("Op") != std::string::npos &&
                line.find("OpLabel") == std::string::npos)
                ++n;
            if (line.find("OpFunctionEnd") != std::string::npos)
                in_function = false;
        }
        count = n;
    }
    std::error_code ec;
    fs::remove_all(dir, ec);
    return count;
}

BenchReport run_bench(const platform::HeadlessContext& context, const ShaderLibrary& library, const BenchOptions& o)
{
    BenchReport report;
    std::vector<Model> models = {{ModelId::unlit}, {ModelId::lambert}};
    for (const Model& m : o.models)
        if (std::find(models.begin(), models.end(), m) == models.end())
            models.push_back(m);

    report.renderer = context.description();
    report.cpus = static_cast<int>(std::thread::hardware_concurrency());
    const char* threads = std::getenv("LP_NUM_THREADS");
    report.lp_num_threads = threads ? threads : "";
    report.width = o.width;
    report.height = o.height;
    report.frames = o.frames;
    report.samples = o.samples;
    report.dispatch = o.dispatch == Dispatch::per_model ? "per-model programs" : "uniform switch";
    if (o.also_uniform_switch)
        report.dispatch += ", and every model again through the uniform switch";
    for (const Model& m : models)
        report.rows.push_back({m, o.dispatch == Dispatch::uniform_switch});
    const size_t timed_rows = models.size() * (o.also_uniform_switch ? 2 : 1);

    // Timing: the production path (4x MSAA, RGBA32F), models interleaved within every
    // repetition so that a drifting machine hits them all alike.
    Renderer renderer(library, o.width, o.height, {o.dispatch, o.samples, false});
    std::unique_ptr<Renderer> uniform;
    if (o.also_uniform_switch)
        uniform = std::make_unique<Renderer>(
            library, o.width, o.height, RenderOptions{Dispatch::uniform_switch, o.samples, false});
    std::vector<GridScene> scenes;
    for (const Model& m : models)
        scenes.push_back(bench_scene(m));
    std::vector<BenchRow> uniform_rows;
    for (const Model& m : models)
        uniform_rows.push_back({m, true});
    // Row k < models.size(): the main design; then the uniform switch, interleaved alike.
    const auto row_renderer = [&](size_t k) -> Renderer& {
        return k < models.size() ? renderer : *uniform;
    };
    for (size_t k = 0; k < timed_rows; ++k) { // compiles programs, builds tables
        for (int w = 0; w < o.warmup; ++w)
            row_renderer(k).draw(scenes[k % models.size()]);
        glFinish();
    }
    using clock = std::chrono::steady_clock;
    for (int f = 0; f < o.frames; ++f) {
        for (size_t k = 0; k < timed_rows; ++k) {
            const auto start = clock::now();
            row_renderer(k).draw(scenes[k % models.size()]);
            glFinish();
            const double ms =
                std::chrono::duration<double, std::milli>(clock::now() - start).count();
            (k < models.size() ? report.rows[k] : uniform_rows[k - models.size()]).ms.push_back(ms);
        }
        if ((f + 1) % std::max(1, o.frames / 5) == 0 || f + 1 == o.frames)
            std::fprintf(stderr, "bench: timing, %d of %d repetitions of %zu models done\n", f + 1,
                         o.frames, models.size());
    }
    const size_t main_rows = report.rows.size();
    if (o.also_uniform_switch)
        report.rows.insert(report.rows.end(), uniform_rows.begin(), uniform_rows.end());
    for (BenchRow& row : report.rows) {
        row.ms_median = median(row.ms);
        row.ms_min = *std::min_element(row.ms.begin(), row.ms.end());
        row.ms_max = *std::max_element(row.ms.begin(), row.ms.end());
    }
    const double unlit_ms = report.rows[0].ms_median, lambert_ms = report.rows[1].ms_median;
    for (BenchRow& row : report.rows) {
        row.ratio_to_lambert = row.ms_median / lambert_ms;
        row.shading_ms = row.ms_median - unlit_ms;
        row.shading_ratio_to_lambert = row.shading_ms / (lambert_ms - unlit_ms);
    }

    if (o.timing_only)
        return report;

    // Accuracy over the dense grid, through the GLSL.
    const std::vector<Angles> grid = dense_angle_grid();
    const std::vector<EvalPoint> points = eval_points(grid);
    const auto values = GlEvaluator(library, models).evaluate(points);
    const Model on_full{ModelId::on_full};
    const glm::dvec3 n(0, 0, 1);
    for (size_t m = 0; m < models.size(); ++m) {
        Accumulator vs_full, vs_own;
        const Model own{models[m].id, false};
        for (size_t k = 0; k < grid.size(); ++k) {
            const double full =
                evaluate(on_full, n, points[k].l, points[k].v, grid[k].sigma, grid[k].rho);
            const double self =
                evaluate(own, n, points[k].l, points[k].v, grid[k].sigma, grid[k].rho);
            const double v = values[m][k];
            vs_full.add(std::isfinite(v) ? error_units(v, full, grid[k].rho) : INFINITY, k);
            vs_own.add(std::isfinite(v) ? error_units(v, self, grid[k].rho) : INFINITY, k);
        }
        const auto describe = [&](size_t k) { return angles_text(grid[k]); };
        report.rows[m].grid_vs_on_full = vs_full.figures(describe);
        report.rows[m].grid_vs_own = vs_own.figures(describe);
        std::fprintf(stderr, "bench: accuracy over the grid, %s (%zu of %zu)\n",
                     models[m].name().c_str(), m + 1, models.size());
    }

    // The grid figures come from eval.frag, which dispatches by uniform: they hold for both
    // designs. The frame figures are measured for the main design only.
    for (size_t k = main_rows; k < report.rows.size(); ++k) {
        report.rows[k].grid_vs_on_full = report.rows[k - main_rows].grid_vs_on_full;
        report.rows[k].grid_vs_own = report.rows[k - main_rows].grid_vs_own;
    }

    // Accuracy over the benchmark frame's pixels, single-sampled so that each pixel is one
    // shading, against the reference at the very normal and sigma it was shaded with.
    Renderer probe(library, o.width, o.height, {o.dispatch, 1, true});
    const glm::dvec3 light = grid_light_direction(scenes[0]);
    for (size_t m = 0; m < models.size(); ++m) {
        probe.draw(scenes[m]);
        const Image color = probe.read_color();
        const std::vector<float> inputs = probe.read_inputs();
        const double rho = scenes[m].rho.y;
        Accumulator vs_full, vs_own;
        const Model own{models[m].id, false};
        for (int y = 0; y < o.height; ++y) {
            for (int x = 0; x < o.width; ++x) {
                const float* in =
                    &inputs[(static_cast<size_t>(o.height - 1 - y) * o.width + x) * 4];
                if (in[0] == 0 && in[1] == 0 && in[2] == 0)
                    continue; // background
                const glm::dvec3 normal(in[0], in[1], in[2]);
                const double sigma = in[3];
                const size_t pixel = static_cast<size_t>(y) * o.width + x;
                const double value = color.rgb[pixel * 3] / M_PI;
                const double full = evaluate(on_full, normal, light, {0, 0, 1}, sigma, rho);
                const double self = evaluate(own, normal, light, {0, 0, 1}, sigma, rho);
                vs_full.add(std::isfinite(value) ? error_units(value, full, rho) : INFINITY, pixel);
                vs_own.add(std::isfinite(value) ? error_units(value, self, rho) : INFINITY, pixel);
            }
        }
        const auto describe = [&](size_t pixel) {
            const int x = int(pixel % o.width), y = int(pixel / o.width);
            const float* in = &inputs[(static_cast<size_t>(o.height - 1 - y) * o.width + x) * 4];
            char buf[96];
            std::snprintf(buf, sizeof buf, "pixel (%d, %d), n=(%.3f, %.3f, %.3f), sigma=%.2g", x, y,
                          in[0], in[1], in[2], in[3]);
            return std::string(buf);
        };
        report.rows[m].frame_vs_on_full = vs_full.figures(describe);
        report.rows[m].frame_vs_own = vs_own.figures(describe);
        report.rows[m].instructions = spirv_instruction_count(library, models[m]);
        if (o.also_uniform_switch)
            report.rows[main_rows + m].instructions =
                spirv_instruction_count(library, models[m], /*uniform_switch=*/true);
        std::fprintf(stderr, "bench: accuracy over the frame and SPIR-V size, %s (%zu of %zu)\n",
                     models[m].name().c_str(), m + 1, models.size());
    }
    return report;
}

std::pair<std::string, std::string> run_scaling(const platform::HeadlessContext& context, const ShaderLibrary& library, int frames,
                                                int samples)
{
    using json = nlohmann::ordered_json;
    using clock = std::chrono::steady_clock;
    const std::vector<Model> models = parse_model_list("lambert,on-simple,on-full");

    // Times `frames` interleaved repetitions of each model's scene; returns the medians.
    const auto time_models = [&](Renderer& renderer, int rows, int columns) {
        std::vector<GridScene> scenes;
        for (const Model& m : models) {
            GridScene scene;
            scene.rows.assign(rows, m);
            scene.sigmas.clear();
            for (int c = 0; c < columns; ++c)
                scene.sigmas.push_back(0.1 + 1.0 * c / std::max(1, columns - 1));
            scenes.push_back(scene);
        }
        for (const GridScene& scene : scenes)
            renderer.draw(scene);
        glFinish();
        std::vector<std::vector<double>> ms(models.size());
        for (int f = 0; f < frames; ++f)
            for (size_t m = 0; m < models.size(); ++m) {
                const auto start = clock::now();
                renderer.draw(scenes[m]);
                glFinish();
                ms[m].push_back(
                    std::chrono::duration<double, std::milli>(clock::now() - start).count());
            }
        std::vector<double> medians;
        for (auto& v : ms)
            medians.push_back(median(v));
        return medians;
    };

    json resolution = json::array(), count = json::array();
    std::ostringstream md;
    md << "Frame time (ms, median of " << frames << ", models interleaved; RGBA32F, " << samples
       << "x MSAA; " << context.description() << ").\n\n### Against resolution (24 spheres)\n\n"
       << "| size | pixels | lambert | on-simple | on-full | lambert ns/pixel "
          "|\n|---|---|---|---|---|---|\n";
    const int sizes[][2] = {{320, 180},   {640, 360},   {960, 540},  {1280, 720},
                            {1920, 1080}, {2560, 1440}, {3840, 2160}};
    for (const auto& size : sizes) {
        Renderer renderer(library, size[0], size[1], {Dispatch::per_model, samples, false});
        const std::vector<double> t = time_models(renderer, 4, 6);
        const double pixels = double(size[0]) * size[1];
        resolution.push_back({{"width", size[0]},
                              {"height", size[1]},
                              {"pixels", pixels},
                              {"lambert", t[0]},
                              {"on-simple", t[1]},
                              {"on-full", t[2]}});
        char buf[160];
        std::snprintf(buf, sizeof buf, "| %dx%d | %.0f | %.2f | %.2f | %.2f | %.2f |\n", size[0],
                      size[1], pixels, t[0], t[1], t[2], t[0] * 1e6 / pixels);
        md << buf;
        std::fprintf(stderr, "bench --scaling: %dx%d done\n", size[0], size[1]);
    }
    md << "\n### Against sphere count (1280x720, the same screen coverage)\n\n"
       << "| spheres | segments each | lambert | on-simple | on-full |\n|---|---|---|---|---|\n";
    Renderer renderer(library, 1280, 720, {Dispatch::per_model, samples, false});
    const int grids[][2] = {{4, 6}, {8, 12}, {16, 24}, {32, 48}, {64, 96}};
    for (const auto& g : grids) {
        const std::vector<double> t = time_models(renderer, g[0], g[1]);
        const int segments =
            sphere_segments_for_radius(layout_grid(g[0], g[1], 1280, 720).front().radius_px);
        count.push_back({{"spheres", g[0] * g[1]},
                         {"segments", segments},
                         {"lambert", t[0]},
                         {"on-simple", t[1]},
                         {"on-full", t[2]}});
        char buf[160];
        std::snprintf(buf, sizeof buf, "| %d | %d | %.2f | %.2f | %.2f |\n", g[0] * g[1], segments,
                      t[0], t[1], t[2]);
        md << buf;
        std::fprintf(stderr, "bench --scaling: %d spheres done\n", g[0] * g[1]);
    }
    const json out{{"renderer", context.description()},
                   {"frames", frames},
                   {"samples", samples},
                   {"resolution", resolution},
                   {"sphere_count", count}};
    return {md.str(), out.dump(2) + "\n"};
}

std::string bench_markdown(const BenchReport& r)
{
    std::ostringstream s;
    s << "Renderer: " << r.renderer << "; " << r.cpus
      << " CPUs; LP_NUM_THREADS=" << (r.lp_num_threads.empty() ? "(default)" : r.lp_num_threads)
      << "; " << r.width << "x" << r.height << ", 24 spheres of one model, " << r.samples
      << "x MSAA RGBA32F; "
      << r.frames << " timed frames per model, interleaved; " << r.dispatch << ".\n\n"
      << "Errors in pi Lr/(rho E0): against the double `on-full` and against the model's own "
         "double reference (isolates float and table error), over the dense angle grid (371 800 "
         "points, grazing included) and over the benchmark frame's pixels.\n\n"
      << "\"shading ms\" is the median above the `unlit` floor (a constant colour through the same "
         "geometry and framebuffer): the model's own cost.\n\n"
      << "| model | ms median | min | max | x lambert | shading ms | shading x lambert | grid vs "
         "on-full max | RMS | grid vs own max | RMS | frame vs on-full max | RMS | frame vs own "
         "max | SPIR-V instructions |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    char buf[512];
    for (const BenchRow& row : r.rows) {
        std::snprintf(
            buf, sizeof buf,
            "| %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.3g | %.3g | %.3g | %.3g | "
            "%.3g | %.3g | %.3g | %s |\n",
            (row.model.name() + (row.uniform_switch ? " [uniform switch]" : "")).c_str(),
            row.ms_median, row.ms_min, row.ms_max, row.ratio_to_lambert, row.shading_ms,
            row.shading_ratio_to_lambert, row.grid_vs_on_full.max, row.grid_vs_on_full.rms,
            row.grid_vs_own.max, row.grid_vs_own.rms, row.frame_vs_on_full.max,
            row.frame_vs_on_full.rms, row.frame_vs_own.max,
            row.instructions ? std::to_string(*row.instructions).c_str() : "-");
        s << buf;
    }
    s << "\nWorst inputs (grid, against on-full):\n\n";
    for (const BenchRow& row : r.rows)
        if (!row.uniform_switch)
            s << "- " << row.model.name() << ": " << row.grid_vs_on_full.worst << "\n";
    return s.str();
}

std::string bench_json(const BenchReport& r)
{
    using json = nlohmann::ordered_json;
    const auto figures = [](const ErrorFigures& e) {
        return json{{"max", e.max}, {"rms", e.rms}, {"worst", e.worst}, {"count", e.count}};
    };
    json models = json::array();
    for (const BenchRow& row : r.rows) {
        models.push_back({{"name", row.model.name()},
                          {"dispatch", row.uniform_switch ? "uniform switch" : "per-model program"},
                          {"ms_median", row.ms_median},
                          {"ms_min", row.ms_min},
                          {"ms_max", row.ms_max},
                          {"ratio_to_lambert", row.ratio_to_lambert},
                          {"shading_ms", row.shading_ms},
                          {"shading_ratio_to_lambert", row.shading_ratio_to_lambert},
                          {"err_vs_on_full_max", row.grid_vs_on_full.max},
                          {"err_vs_on_full_rms", row.grid_vs_on_full.rms},
                          {"err_vs_own_max", row.grid_vs_own.max},
                          {"err_vs_own_rms", row.grid_vs_own.rms},
                          {"instructions", row.instructions ? json(*row.instructions) : json()},
                          {"grid_vs_on_full", figures(row.grid_vs_on_full)},
                          {"grid_vs_own", figures(row.grid_vs_own)},
                          {"frame_vs_on_full", figures(row.frame_vs_on_full)},
                          {"frame_vs_own", figures(row.frame_vs_own)},
                          {"ms", row.ms}});
    }
    return json{{"renderer", r.renderer},
                {"cpus", r.cpus},
                {"lp_num_threads", r.lp_num_threads.empty() ? json() : json(r.lp_num_threads)},
                {"size", {r.width, r.height}},
                {"frames", r.frames},
                {"samples", r.samples},
                {"dispatch", r.dispatch},
                {"units", "pi Lr/(rho E0)"},
                {"models", models}}
               .dump(2) +
           "\n";
}

} // namespace onlab
