// What the timing studies share: the benchmark frame's scene, the interleaved timing loop and its
// statistic (bench, scaling, the LUT study and the error table's costs time frames alike).
#pragma once

#include <functional>
#include <vector>

#include "brdf/models.h"
#include "render/renderer.h"
#include "scene/frame_plan.h"
#include "scene/scene.h"

namespace onlab {

// The benchmark frame: every sphere one model, `rows` rows of it, sigma from 0.1 to 1.1 across
// the `columns` columns (the default 4 x 6: 0.1, 0.3, ..., 1.1, 24 spheres).
GridScene bench_scene(const Model& model, int rows = 4, int columns = 6);

// The draws of every item before its timed frames: they compile its programs and build its
// tables, and every study warms up alike, so that the same frame times the same in each.
constexpr int kWarmupFrames = 3;

// One thing to time: a renderer and the scene it draws (both outlive the timing), and the tables
// its frame samples where not the product's (a study's own: the frame's plan takes them).
struct TimedDraw {
    Renderer* renderer;
    const GridScene* scene;
    std::vector<TableSpec> tables = {};
};

// The item's frame: its scene planned and drawn, as Renderer::draw(scene) does, with its tables.
void draw_item(const TimedDraw& item);

// What the timed window cost besides the frames: the minor page faults of the whole process
// (llvmpipe's threads included) per timed frame. A frame that faults in memory pays the kernel
// for it, which is no part of the frame's own work.
struct TimingWindow {
    double page_faults_per_frame = 0;
};

// Draws each item `warmup` times (compiling its programs, building its tables), then times
// `frames` repetitions in which every item draws once, in list order: interleaved, so that a
// drifting machine (thermal state, a neighbour's load) hits every item alike. Each draw is bounded
// by glFinish, so a time is the whole frame's. Returns each item's times in ms, in run order.
// `progress(done)` is called after each repetition, if given; `window`, if given, gets the page
// faults of the timed frames.
//
// Before timing it keeps the C library from returning freed heap to the kernel: Mesa frees
// megabytes a frame, and a trimmed heap has the next frame fault every page in again, a cost that
// would then depend on what the process freed before timing (bench's page_faults_per_frame).
std::vector<std::vector<double>> time_interleaved(const std::vector<TimedDraw>& items, int frames,
                                                  int warmup,
                                                  const std::function<void(int)>& progress = {},
                                                  TimingWindow* window = nullptr);

// The median of a sample (the benchmark's statistic: robust to a noisy machine's outliers).
double median(std::vector<double> values);

// Two rows' interleaved frames, pair by pair (frame k of one beside frame k of the other, so that
// a drift of the machine hits both alike): in how many pairs `a` was the slower, and the two-sided
// sign test's p of that count under "neither is slower" (Binomial(frames, 1/2)). It assumes
// nothing about the noise's shape, and with few frames it can call no difference (2 frames: p =
// 0.5; 6 is the fewest that can reach 0.05). The one sign test of the project: the studies' JSON
// carries its results (studies/sign_test_json.h); scripts/ only presents them.
struct SignTest {
    static constexpr double kLevel = 0.05; // the two-sided level a difference is called at
    int slower = 0, frames = 0;            // frames: the pairs that are not ties
    double p = 1;
    // `a` slower than `b` beyond the noise: at the level, in most pairs.
    bool slower_beyond_noise() const { return p < kLevel && 2 * slower > frames; }
    bool faster_beyond_noise() const { return p < kLevel && 2 * slower < frames; }
    // "slower", "faster" or "same" (within the noise).
    const char* verdict() const;
};
SignTest sign_test(const std::vector<double>& a, const std::vector<double>& b);
// The spread of a sample: its upper quartile less its lower, as the sorted values' ranks 3n/4
// and n/4 (0 for an empty sample).
double interquartile_range(std::vector<double> values);

} // namespace onlab
