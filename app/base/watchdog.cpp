// base/watchdog.h: a thread that waits for the scope's end or the deadline, whichever is first.
#include "base/watchdog.h"

#include "base/coverage.h"
#include "base/fd.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

namespace onlab {

namespace {

} // namespace

Watchdog::Watchdog(double seconds, std::string message)
    : line_("onlab: " + std::move(message) + "\n")
{
    if (seconds > 0 && std::isfinite(seconds))
        thread_ = std::thread([this, seconds] { watch(seconds); });
}

Watchdog::~Watchdog()
{
    if (!thread_.joinable())
        return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        done_ = true;
    }
    wake_.notify_one();
    thread_.join();
}

void Watchdog::watch(double seconds)
{
    // steady_clock: a wall-clock change (NTP, a suspended laptop's resume) must not fire it.
    // At most 1e9 s (31 years): a larger double would overflow the clock's integer ticks.
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(std::min(seconds, 1e9)));
    std::unique_lock<std::mutex> lock(mutex_);
    if (wake_.wait_until(lock, deadline, [this] { return done_; }))
        return;
    // write(2), not stdio: the stuck thread may hold stdio's lock.
    write_all(STDERR_FILENO, line_.data(), line_.size());
    dump_coverage(); // coverage builds only: the counters this process ran
    ::_exit(2);
}

} // namespace onlab
