// truth/chunked_run.h: the chunks of every row run once each, the progress callback counts them
// one call at a time to the total, and a chunk that throws stops the run and its error reaches the
// caller, on one thread or several.
#include <doctest/doctest.h>

#include <stdexcept>
#include <utility>
#include <vector>

#include "truth/chunked_run.h"

using namespace onlab::truth;
using detail::Rng;
using detail::Sample;

namespace {

// Three chunks a row: two whole ones and five samples over.
constexpr std::uint64_t kSamples = 2 * kChunkSamples + 5;

Options options(unsigned threads, std::vector<std::pair<size_t, size_t>>& calls)
{
    Options o;
    o.samples = kSamples;
    o.threads = threads;
    o.progress = [&calls](size_t done, size_t all) { calls.emplace_back(done, all); };
    return o;
}

// The row's number as every sample's value: each row's mean is exactly it, its variance 0.
Sample row_value(size_t row, Rng&)
{
    const double x = double(row);
    return {x, x, x, row == 2};
}

} // namespace

TEST_SUITE("chunked run")
{
    TEST_CASE("progress counts every chunk once, in order, to the total, on 1 and 2 threads")
    {
        for (unsigned threads : {1u, 2u}) {
            CAPTURE(threads);
            std::vector<std::pair<size_t, size_t>> calls;
            const auto rows = detail::run(3, options(threads, calls), row_value);
            REQUIRE(calls.size() == 9); // 3 rows x 3 chunks
            for (size_t k = 0; k < calls.size(); ++k) {
                CHECK(calls[k].first == k + 1);
                CHECK(calls[k].second == 9);
            }
            REQUIRE(rows.size() == 3);
            for (size_t row = 0; row < 3; ++row) {
                CHECK(rows[row].all.n == kSamples);
                CHECK(rows[row].all.mean == double(row));
                CHECK(rows[row].all.m2 == 0);
                CHECK(rows[row].capped == (row == 2 ? kSamples : 0));
            }
        }
    }

    TEST_CASE("a chunk that throws: its error reaches the caller and the run stops")
    {
        const auto failing = [](size_t row, Rng& rng) {
            if (row == 1)
                throw std::runtime_error("row 1: no such cavity");
            return row_value(row, rng);
        };
        for (unsigned threads : {1u, 2u}) {
            CAPTURE(threads);
            std::vector<std::pair<size_t, size_t>> calls;
            CHECK_THROWS_WITH_AS(detail::run(3, options(threads, calls), failing),
                                 "row 1: no such cavity", std::runtime_error);
            // Row 1's chunks never finish, so at most row 0's and row 2's are counted.
            CHECK(calls.size() <= 6);
            if (threads == 1)
                CHECK(calls.size() == 3); // row 0's three chunks, then the throw: nothing after
        }
    }
}
