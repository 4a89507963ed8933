// A deadline on a block of code that may never return (a user's shader on llvmpipe, which has no
// GPU watchdog): past it, one line on stderr and exit code 2, from a thread of its own.
#pragma once

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace onlab {

// Watchdog dog(seconds, "file:x.glsl: no result after 20 s (--eval-timeout)"); then the work.
// If the Watchdog is still alive `seconds` after its construction, its thread writes
// "onlab: MESSAGE" and a newline to stderr and ends the process with _exit(2): no destructors, no
// atexit handlers, no stdio flush, since the thread that would run them is stuck inside the
// driver (possibly holding its locks). Output files are written atomically (base/files.h), so a
// process stopped this way leaves at most a temporary sibling, never a half-written file.
//
// Not firing costs one thread start and join (tens of microseconds: tests/base/test_watchdog.cpp
// prints the figure), so it may wrap every draw; seconds <= 0 or infinite disarms it (no thread).
class Watchdog {
  public:
    Watchdog(double seconds, std::string message);
    ~Watchdog(); // wakes the thread and joins it
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

  private:
    void watch(double seconds);

    std::string line_; // "onlab: MESSAGE\n", built before the thread starts
    std::mutex mutex_;
    std::condition_variable wake_;
    bool done_ = false;
    std::thread thread_;
};

} // namespace onlab
