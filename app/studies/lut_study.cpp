// The LUT study.
#include "studies/lut_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "brdf/probes.h"
#include "brdf/models.h"
#include "brdf/angle_grid.h"
#include "lut/sin_tan_lut.h"
#include "platform/headless.h"
#include "studies/bench.h"
#include "render/eval_gl.h"
#include "render/renderer.h"

namespace onlab {

namespace {

struct Variant {
    int size;
    GLenum format;
    LutMapping mapping;
    GLenum filter;
    SinTanLut table;
    double away_max = 0, away_sum_sq = 0, grazing_max = 0;
    size_t away_count = 0;
    std::vector<double> ms;
    std::unique_ptr<Renderer> renderer;

    std::vector<std::string> defines() const
    {
        return {"ONLAB_LUT_MAPPING " + std::to_string(int(mapping))};
    }
    size_t bytes() const { return size_t(size) * size * (format == GL_R16F ? 2 : 4); }
};

} // namespace

std::pair<std::string, std::string> run_lut_study(const platform::HeadlessContext& context, const ShaderLibrary& library, int frames)
{
    using json = nlohmann::ordered_json;
    const Model lut_model = parse_model("on-simple+lut");

    std::vector<Variant> variants;
    for (LutMapping mapping : {LutMapping::sqrt_centred, LutMapping::cos_centred,
                               LutMapping::chapter_offset, LutMapping::chapter_centred})
        for (int size : {64, 128, 256, 512, 1024})
            for (GLenum format : {GL_R32F, GL_R16F})
                for (GLenum filter : {GL_LINEAR, GL_NEAREST})
                    variants.push_back({size, format, mapping, filter, make_lut(mapping, size)});

    // Error over the dense grid, through the GLSL, against the double on-simple.
    const std::vector<Angles> grid = dense_angle_grid();
    const std::vector<EvalPoint> points = eval_points(grid);
    std::vector<double> reference;
    for (const EvalPoint& p : points)
        reference.push_back(evaluate(Model{ModelId::on_simple}, {0, 0, 1}, p.l, p.v, p.sigma, p.rho));
    for (size_t i = 0; i < variants.size(); ++i) {
        Variant& v = variants[i];
        EvalOptions options;
        options.onlab_lut = &v.table;
        options.lut_format = v.format;
        options.lut_filter = v.filter;
        options.defines = v.defines();
        const auto values = GlEvaluator(library, {lut_model}, options).evaluate(points);
        for (size_t k = 0; k < grid.size(); ++k) {
            const double e = std::isfinite(values[0][k])
                                 ? error_units(values[0][k], reference[k], grid[k].rho)
                                 : INFINITY;
            if (near_grazing(grid[k])) {
                v.grazing_max = std::max(v.grazing_max, e);
            } else {
                v.away_max = std::max(v.away_max, e);
                v.away_sum_sq += e * e;
                ++v.away_count;
            }
        }
        if ((i + 1) % 10 == 0)
            std::fprintf(stderr, "bench --lut-study: error of %zu of %zu tables done\n", i + 1,
                         variants.size());
    }

    // Time: the benchmark frame (1280x720, single-sampled so that less fixed cost surrounds the
    // lookup) with each table, interleaved with lambert and the exact on-simple.
    GridScene scene;
    scene.rows.assign(4, lut_model);
    scene.sigmas = {0.1, 0.3, 0.5, 0.7, 0.9, 1.1};
    GridScene exact = scene, lambert = scene;
    exact.rows.assign(4, parse_model("on-simple"));
    lambert.rows.assign(4, parse_model("lambert"));
    Renderer exact_renderer(library, 1280, 720, {Dispatch::per_model, 1, false});
    for (Variant& v : variants) {
        RenderOptions options{Dispatch::per_model, 1, false};
        options.defines = v.defines();
        options.onlab_lut = &v.table;
        options.lut_format = v.format;
        options.lut_filter = v.filter;
        v.renderer = std::make_unique<Renderer>(library, 1280, 720, options);
        v.renderer->draw(scene); // compile, upload
    }
    exact_renderer.draw(exact);
    exact_renderer.draw(lambert);
    glFinish();
    std::vector<double> exact_ms, lambert_ms;
    using clock = std::chrono::steady_clock;
    const auto timed = [&](Renderer& r, const GridScene& s) {
        const auto start = clock::now();
        r.draw(s);
        glFinish();
        return std::chrono::duration<double, std::milli>(clock::now() - start).count();
    };
    for (int f = 0; f < frames; ++f) {
        exact_ms.push_back(timed(exact_renderer, exact));
        lambert_ms.push_back(timed(exact_renderer, lambert));
        for (Variant& v : variants)
            v.ms.push_back(timed(*v.renderer, scene));
        std::fprintf(stderr, "bench --lut-study: timing, %d of %d repetitions done\n", f + 1,
                     frames);
    }
    const double exact_median = median(exact_ms), lambert_median = median(lambert_ms);

    std::ostringstream md;
    md << "`on-simple+lut` with each table against the double `on-simple`, in pi Lr/(rho E0), over "
          "the dense angle grid (away: both theta <= 80 deg). Time: the benchmark frame, 1280x720, "
          "single-sampled RGBA32F, 24 spheres, median of "
       << frames << " interleaved frames; " << context.description() << ".\n\n"
       << "Baselines in the same run: `lambert` " << lambert_median << " ms; the exact trig-free "
       << "`on-simple` " << exact_median << " ms (its error: float rounding only, below 2e-7).\n\n"
       << "| mapping | size | format | filter | bytes | max away | RMS away | max grazing | ms | "
          "x on-simple |\n|---|---|---|---|---|---|---|---|---|---|\n";
    json rows = json::array();
    char buf[320];
    for (Variant& v : variants) {
        v.renderer.reset();
        const double ms = median(v.ms);
        const double rms = std::sqrt(v.away_sum_sq / std::max<size_t>(1, v.away_count));
        std::snprintf(buf, sizeof buf,
                      "| %s | %d | %s | %s | %zu | %.3g | %.3g | %.3g | %.2f | %.2f |\n",
                      mapping_name(v.mapping), v.size, v.format == GL_R16F ? "R16F" : "R32F",
                      v.filter == GL_LINEAR ? "linear" : "nearest", v.bytes(), v.away_max, rms,
                      v.grazing_max, ms, ms / exact_median);
        md << buf;
        rows.push_back({{"mapping", mapping_name(v.mapping)},
                        {"size", v.size},
                        {"format", v.format == GL_R16F ? "R16F" : "R32F"},
                        {"filter", v.filter == GL_LINEAR ? "linear" : "nearest"},
                        {"bytes", v.bytes()},
                        {"err_away_max", v.away_max},
                        {"err_away_rms", rms},
                        {"err_grazing_max", v.grazing_max},
                        {"ms_median", ms},
                        {"ratio_to_on_simple", ms / exact_median}});
    }
    const json out{{"renderer", context.description()},
                   {"frames", frames},
                   {"lambert_ms", lambert_median},
                   {"on_simple_ms", exact_median},
                   {"tables", rows}};
    return {md.str(), out.dump(2) + "\n"};
}

} // namespace onlab
