// The benchmark frame's scene and the interleaved timing loop.
#include "studies/timing.h"

#include <algorithm>
#include <chrono>

#include "gl/gl.h"

namespace onlab {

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
                                                  const std::function<void(int)>& progress)
{
    for (const TimedDraw& item : items) {
        for (int w = 0; w < warmup; ++w)
            item.renderer->draw(*item.scene);
        glFinish();
    }
    using clock = std::chrono::steady_clock;
    std::vector<std::vector<double>> ms(items.size());
    for (int f = 0; f < frames; ++f) {
        for (size_t k = 0; k < items.size(); ++k) {
            const auto start = clock::now();
            items[k].renderer->draw(*items[k].scene);
            glFinish();
            ms[k].push_back(
                std::chrono::duration<double, std::milli>(clock::now() - start).count());
        }
        if (progress)
            progress(f + 1);
    }
    return ms;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace onlab
