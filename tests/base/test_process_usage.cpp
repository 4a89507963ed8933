#include <doctest/doctest.h>

#include <chrono>
#include <cstring>
#include <memory>
#include <thread>

#include "base/process_usage.h"

using namespace onlab;

TEST_SUITE("process_usage")
{
    TEST_CASE("resident_memory and minor_page_faults: 64 MiB written on the heap show as that "
              "much more anonymous memory, faulted in page by page; the parts add up to the total")
    {
        const ResidentMemory before = resident_memory();
        CHECK(before.anonymous > 0);
        CHECK(before.file > 0); // this executable and its libraries, at least
        CHECK(before.total() == doctest::Approx(before.anonymous + before.file + before.shared));
        const size_t bytes = size_t(64) << 20;
        const std::unique_ptr<char[]> block(new char[bytes]);
        const long faults = minor_page_faults();
        std::memset(block.get(), 1, bytes); // touched: resident, not just reserved
        // One fault a page on first touch: 16384 of 4 KiB, or 32 where the kernel gives 2 MiB.
        const long faulted = minor_page_faults() - faults;
        CHECK(faulted >= 32);
        CHECK(faulted <= 16384 + 1024);
        const ResidentMemory after = resident_memory();
        CHECK(after.anonymous - before.anonymous >= 60);
        CHECK(after.anonymous - before.anonymous <= 80);
        CHECK(block[bytes - 1] == 1);
    }

    TEST_CASE("cpu_seconds: grows by the CPU time spent, not by the time slept")
    {
        const double start = cpu_seconds();
        CHECK(start > 0);
        volatile double x = 0;
        double spent = 0;
        while ((spent = cpu_seconds() - start) < 0.05)
            for (int k = 0; k < 100000; ++k)
                x = x + 1e-9 * k;
        CHECK(spent >= 0.05);
        CHECK(spent < 1.0);
        const double before_sleep = cpu_seconds();
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        CHECK(cpu_seconds() - before_sleep < 0.1);
    }
}
