// The simulation's sums, the same on any number of threads: each row's samples in chunks of
// kChunkSamples, the chunks shared among the threads, each chunk's statistics merged in chunk
// order. Internal to truth/.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "truth/cavity_tracer.h"
#include "truth/sampling.h"
#include "truth/vcavity.h"

namespace onlab::truth::detail {

// Welford 1962 per sample, Chan, Golub & LeVeque 1979 to merge: constant samples give their value
// and a zero variance exactly (sigma = 0), and no sum of squares cancels.
struct Stat {
    std::uint64_t n = 0;
    double mean = 0, m2 = 0;

    void add(double x)
    {
        ++n;
        const double d = x - mean;
        mean += d / double(n);
        m2 += d * (x - mean);
    }

    void merge(const Stat& o)
    {
        if (o.n == 0)
            return;
        const std::uint64_t total = n + o.n;
        const double d = o.mean - mean;
        mean += d * (double(o.n) / double(total));
        m2 += o.m2 + d * d * (double(n) * double(o.n) / double(total));
        n = total;
    }

    double standard_error() const
    {
        // n >= 2 is checked up front; m2 >= 0 in exact arithmetic, the max guards rounding.
        return std::sqrt(std::max(m2, 0.0) / double(n - 1) / double(n));
    }
};

struct ChunkStats {
    Stat one, two, all;
    std::uint64_t capped = 0;
};

// Runs `sample(row, rng) -> Sample` opt.samples times per row, in chunks of kChunkSamples shared
// among the threads, and merges each row's chunks in chunk order: the bits depend on the inputs and
// the chunk size, not on the threads.
template <typename SampleFn>
std::vector<ChunkStats> run(std::size_t rows, const Options& opt, const SampleFn& sample)
{
    const std::uint64_t chunks = (opt.samples + kChunkSamples - 1) / kChunkSamples;
    const std::size_t tasks = rows * std::size_t(chunks);
    std::vector<ChunkStats> per_chunk(tasks);
    std::atomic<std::size_t> next{0};
    std::size_t done = 0;
    std::mutex progress_mutex;
    std::exception_ptr error;
    std::atomic<bool> failed{false};

    const auto work = [&] {
        try {
            for (std::size_t t; !failed && (t = next.fetch_add(1)) < tasks;) {
                const std::size_t row = t / chunks;
                const std::uint64_t chunk = t % chunks;
                const std::uint64_t count =
                    std::min(kChunkSamples, opt.samples - chunk * kChunkSamples);
                ChunkStats& cs = per_chunk[t];
                for (std::uint64_t i = 0; i < count; ++i) {
                    Rng rng(opt.seed, row, chunk * kChunkSamples + i);
                    const Sample s = sample(row, rng);
                    cs.one.add(s.one);
                    cs.two.add(s.two);
                    cs.all.add(s.all);
                    cs.capped += s.capped;
                }
                if (opt.progress) {
                    const std::lock_guard<std::mutex> lock(progress_mutex);
                    opt.progress(++done, tasks);
                }
            }
        } catch (...) {
            const std::lock_guard<std::mutex> lock(progress_mutex);
            if (!error)
                error = std::current_exception();
            failed = true;
        }
    };

    unsigned threads = opt.threads ? opt.threads : std::thread::hardware_concurrency();
    threads = unsigned(std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(tasks, 1)));
    if (threads == 1) {
        work();
    } else {
        std::vector<std::thread> pool;
        for (unsigned i = 0; i < threads; ++i)
            pool.emplace_back(work);
        for (std::thread& th : pool)
            th.join();
    }
    if (error)
        std::rethrow_exception(error);

    std::vector<ChunkStats> per_row(rows);
    for (std::size_t row = 0; row < rows; ++row)
        for (std::uint64_t chunk = 0; chunk < chunks; ++chunk) {
            const ChunkStats& cs = per_chunk[row * chunks + chunk];
            per_row[row].one.merge(cs.one);
            per_row[row].two.merge(cs.two);
            per_row[row].all.merge(cs.all);
            per_row[row].capped += cs.capped;
        }
    return per_row;
}

} // namespace onlab::truth::detail
