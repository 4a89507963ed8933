// The one error accumulator of every report: max, RMS and where the max is.
#pragma once

#include <cmath>
#include <cstddef>

namespace onlab {

// Errors added one at a time, each with the index of where it was measured. A NaN is counted
// apart and left out of max and RMS (it would hide every other figure); an infinite error counts,
// so a caller that wants a non-finite value to show in the max adds INFINITY for it.
struct ErrorAccumulator {
    double max = 0, sum_sq = 0;
    std::size_t count = 0, non_finite = 0;
    std::size_t worst = 0; // where max was first reached; valid if count > 0

    void add(double error, std::size_t where = 0)
    {
        if (std::isnan(error)) {
            ++non_finite;
            return;
        }
        sum_sq += error * error;
        if (count == 0 || error > max) {
            max = error;
            worst = where;
        }
        ++count;
    }
    double rms() const { return count ? std::sqrt(sum_sq / double(count)) : 0.0; }
};

} // namespace onlab
