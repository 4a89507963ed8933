// Work that may crash, hang or exhaust memory (a stranger's shader in the GL driver), run in a
// child process so that the parent survives it and reports it in one line.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace onlab {

// Whether run_isolated bounds the child's memory: not in an AddressSanitizer (or ThreadSanitizer)
// build, whose runtime reserves terabytes of address space at start (shadow memory, its
// allocator's regions), so any RLIMIT_AS a user would set is below what the process already has
// and every later mapping would fail. There the limit is skipped (and its tests with it); time and
// signals still hold.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ONLAB_ISOLATE_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ONLAB_ISOLATE_SANITIZED 1
#endif
#endif
#ifdef ONLAB_ISOLATE_SANITIZED
constexpr bool kIsolateBoundsMemory = false;
#else
constexpr bool kIsolateBoundsMemory = true;
#endif

// The wall clock of a user model's whole isolated run unless --timeout says otherwise.
constexpr double kDefaultTimeoutSeconds = 600;

struct IsolateLimits {
    std::size_t memory_bytes = 0; // the child's RLIMIT_AS (its whole address space); 0: none
    double seconds = 0;           // wall clock from the fork to the result; <= 0: none
    std::string what;             // the noun that opens each message: "checking file:x.glsl"
    // The options that change the bounds, named in the messages so the user knows what to raise.
    std::string memory_option = "--memory-limit";
    std::string time_option = "--timeout";
};

// Runs work() in a forked child and returns the bytes it returned. In the child, before work:
// its own process group, death with the parent (PR_SET_PDEATHSIG), nice +10 so that a runaway
// compile leaves the machine responsive, RLIMIT_AS = memory_bytes (see kIsolateBoundsMemory),
// LP_NUM_THREADS = min(cores, 8) unless set (llvmpipe's threads' stacks count in RLIMIT_AS), and
// MESA_SHADER_CACHE_DISABLE=true (no entries for a stranger's shader left in ~/.cache).
// A UsageError or EnvironmentError thrown in the child is thrown again here with its message.
// Everything else becomes one UsageError "WHAT: ..." (main prints it, exit code 2):
//   no result after N s (TIME_OPTION)          the child's process group is killed
//   ran out of memory (limit N MiB, MEMORY_OPTION)   std::bad_alloc, or operator new failing
//                                                    before a crash, or a fatal signal with the
//                                                    address space's peak within 1/8 of the limit
//   the driver crashed (signal N, NAME)       any other fatal signal
//   the driver crashed (exit code N)          exit() or a sanitizer's report inside work
// Exit code 2 with no result is a Watchdog (base/watchdog.h) that fired in the child and printed
// its own line: that comes back as ReportedError (main adds nothing, exit code 2).
// Another exception in the child comes back as std::runtime_error (main: internal error, 1).
//
// Caution: call it with no GL context made, and from one thread. fork copies the calling thread
// only: a lock another thread held (the driver's, a library's) stays locked in the child, and a
// context's driver threads (llvmpipe's) do not exist there; work() makes its own context. Idle
// threads that a library's static initialiser started are harmless, and onlab has some (log4cplus,
// linked under OpenImageIO, starts a pool of 4 at load): they hold no lock while they wait, glibc
// takes malloc's and stdio's own locks across fork, and the child never calls their library. So
// other threads are not refused; a child that deadlocks on one anyway ends at the deadline.
// Output the child prints (stdout, stderr) goes where the parent's does; what work returns is the
// result. Not for valgrind: the suite's valgrind tests run commands that do not fork.
std::string run_isolated(const std::function<std::string()>& work, const IsolateLimits& limits);

} // namespace onlab
