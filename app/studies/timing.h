// What the timing studies share: the benchmark frame's scene, the interleaved timing loop and its
// statistic (bench, scaling, the LUT study and the error table's costs time frames alike).
#pragma once

#include <functional>
#include <vector>

#include "brdf/models.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace onlab {

// The benchmark frame: every sphere one model, `rows` rows of it, sigma from 0.1 to 1.1 across
// the `columns` columns (the default 4 x 6: 0.1, 0.3, ..., 1.1, 24 spheres).
GridScene bench_scene(const Model& model, int rows = 4, int columns = 6);

// One thing to time: a renderer and the scene it draws (both outlive the timing).
struct TimedDraw {
    Renderer* renderer;
    const GridScene* scene;
};

// Draws each item `warmup` times (compiling its programs, building its tables), then times
// `frames` repetitions in which every item draws once, in list order: interleaved, so that a
// drifting machine (thermal state, a neighbour's load) hits every item alike. Each draw is bounded
// by glFinish, so a time is the whole frame's. Returns each item's times in ms, in run order.
// `progress(done)` is called after each repetition, if given.
std::vector<std::vector<double>> time_interleaved(const std::vector<TimedDraw>& items, int frames,
                                                  int warmup,
                                                  const std::function<void(int)>& progress = {});

// The median of a sample (the benchmark's statistic: robust to a noisy machine's outliers).
double median(std::vector<double> values);

} // namespace onlab
