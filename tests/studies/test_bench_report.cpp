// studies/bench.h's report from hand-made rows: a figure that was measured is printed, one that
// was not (or could not be) says which, cell by cell, and the environment's thread count is named.
#include <doctest/doctest.h>

#include <string>

#include "brdf/models.h"
#include "studies/bench.h"

using namespace onlab;

namespace {

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

BenchRow timed_row(const Model& model, double ms, double ratio)
{
    BenchRow row{};
    row.model = model;
    row.ms = {ms, ms};
    row.ms_median = ms;
    row.ms_min = ms - 0.5;
    row.ms_max = ms + 1;
    row.ratio_to_lambert = ratio;
    return row;
}

ErrorFigures figures(double max, double rms) { return {max, rms, "theta_i 80", 100}; }

// Every figure of a row measured: on-full, through the main design.
BenchRow measured_row()
{
    BenchRow row = timed_row(Model{ModelId::on_full}, 2, 2);
    row.shading_ms = 1.25;
    row.shading_ratio_to_lambert = 1.5;
    row.grid_vs_on_full = figures(1e-6, 5e-7);
    row.grid_vs_own = figures(2e-6, 6e-7);
    row.frame_vs_on_full = figures(3e-6, 7e-7);
    row.frame_vs_own = figures(4e-6, 8e-7);
    row.instructions = 120;
    return row;
}

BenchReport report(const std::string& lp_num_threads)
{
    BenchReport r;
    r.renderer = "llvmpipe";
    r.cpus = 2;
    r.lp_num_threads = lp_num_threads;
    r.width = 64;
    r.height = 36;
    r.frames = 2;
    r.warmup = 1;
    r.dispatch = "per-model programs";
    r.geometry = "impostors";
    r.rows = {timed_row(Model{ModelId::lambert}, 1, 1), measured_row()};
    BenchRow user = timed_row(parse_model("file:my.glsl"), 3, 3);
    user.uniform_switch = true;
    r.rows.push_back(user);
    return r;
}

} // namespace

TEST_SUITE("bench")
{
    TEST_CASE("bench's Markdown: each figure measured, not measurable or not measured, by cell")
    {
        const std::string md = bench_markdown(report("3"));
        // Nothing measured but the times: the shading too close to the floor, no error pass.
        CHECK(contains(md, "\n| lambert | 1.00 | 0.50 | 2.00 | 1.00 | not measurable at this size "
                           "| not measurable at this size | - | - | - | - | - | - | - | - |\n"));
        CHECK(contains(md, "\n| on-full | 2.00 | 1.50 | 3.00 | 2.00 | 1.25 | 1.50 | 1e-06 | 5e-07 "
                           "| 2e-06 | 6e-07 | 3e-06 | 7e-07 | 4e-06 | 120 |\n"));
        // The frame-vs-own column has no RMS: a single "-" when the row has none.
        CHECK(contains(md, "\n| file:my.glsl [uniform switch: its own program] | 3.00 | 2.50 | "
                           "4.00 | 3.00 | not measurable at this size | not measurable at this "
                           "size | - | - | - | - | - | - | - | - |\n"));
        CHECK(contains(md, "- on-full: theta_i 80\n"));
        CHECK(!contains(md, "- lambert: "));
        CHECK(contains(md, "Renderer: llvmpipe; 2 CPUs; LP_NUM_THREADS=3; 64x36, "));
        CHECK(contains(bench_markdown(report("")), "; LP_NUM_THREADS=(default); "));
    }
}
