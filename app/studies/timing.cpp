// The benchmark frame's scene, the interleaved timing loop and the sign test that judges its rows.
#include "studies/timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if __has_include(<valgrind/callgrind.h>) // the valgrind package, which scripts/setup installs
#include <valgrind/callgrind.h>
#endif

#include "base/process_usage.h"
#include "gl/gl.h"

namespace onlab {

namespace {

// Freed heap stays with the process (see time_interleaved). Both thresholds are set, at the
// ceiling glibc's own adjustment would reach (32 MiB: smaller blocks from the heap) and far above
// any frame's allocations, which also stops that adjustment: every timed window runs under the
// same rule, however the process allocated before it.
void keep_freed_heap()
{
#if defined(__GLIBC__)
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

// One timed frame. Not inlined: scripts/instructions counts the instructions run inside it under
// callgrind (--toggle-collect), llvmpipe's rasterizer and JIT shaders included where it runs them
// on this thread (LP_NUM_THREADS=0); each call ends a callgrind dump named after its first
// row's model (no effect outside valgrind).
__attribute__((noinline)) double timed_frame(const TimedDraw& item)
{
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    draw_item(item);
    glFinish();
    const double ms = std::chrono::duration<double, std::milli>(clock::now() - start).count();
#ifdef CALLGRIND_DUMP_STATS_AT
    if (RUNNING_ON_VALGRIND && !item.scene->rows.empty()) {
        const std::string name = item.scene->rows[0].name(); // outlives the request
        CALLGRIND_DUMP_STATS_AT(name.c_str());
    }
#endif
    return ms;
}

} // namespace

void draw_item(const TimedDraw& item)
{
    if (item.tables.empty())
        return item.renderer->draw(*item.scene);
    FramePlan plan = plan_frame(*item.scene, item.renderer->frame());
    plan.tables = item.tables;
    item.renderer->draw(plan);
}

GridScene bench_scene(const Model& model, int rows, int columns)
{
    GridScene scene;
    scene.rows.assign(rows, model);
    scene.sigmas.clear();
    // Tenths over ten, each step exact in integers, so that 4 x 6 gives the doubles nearest 0.1,
    // 0.3, ..., 1.1 (the literals the benchmark's figures were first measured with).
    for (int c = 0; c < columns; ++c)
        scene.sigmas.push_back((1.0 + 10.0 * c / std::max(1, columns - 1)) / 10);
    return scene;
}

std::vector<std::vector<double>> time_interleaved(const std::vector<TimedDraw>& items, int frames,
                                                  int warmup,
                                                  const std::function<void(int)>& progress,
                                                  TimingWindow* window)
{
    keep_freed_heap();
    for (const TimedDraw& item : items) {
        for (int w = 0; w < warmup; ++w)
            draw_item(item);
        glFinish();
    }
    std::vector<std::vector<double>> ms(items.size());
    const long faults_before = minor_page_faults();
    for (int f = 0; f < frames; ++f) {
        for (size_t k = 0; k < items.size(); ++k)
            ms[k].push_back(timed_frame(items[k]));
        if (progress)
            progress(f + 1);
    }
    if (window && frames > 0 && !items.empty())
        window->page_faults_per_frame =
            double(minor_page_faults() - faults_before) / (double(frames) * items.size());
    return ms;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

SignTest sign_test(const std::vector<double>& a, const std::vector<double>& b)
{
    SignTest t;
    for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
        if (a[k] != b[k]) { // a tie says nothing either way
            ++t.frames;
            t.slower += a[k] > b[k];
        }
    // P(X <= min(slower, frames - slower)) for X ~ Binomial(frames, 1/2), term by term in logs
    // (2^-frames underflows beyond 1074 frames), doubled for the two sides.
    const int n = t.frames, k = std::min(t.slower, n - t.slower);
    double tail = 0;
    for (int i = 0; i <= k; ++i)
        tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                         n * std::log(2.0));
    t.p = std::min(1.0, 2 * tail);
    return t;
}

const char* SignTest::verdict() const
{
    return slower_beyond_noise() ? "slower" : faster_beyond_noise() ? "faster" : "same";
}

double interquartile_range(std::vector<double> v)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[3 * v.size() / 4] - v[v.size() / 4];
}

} // namespace onlab
