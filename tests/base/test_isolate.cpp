// base/isolate.h: the child's result comes back whole; its hang, crash, exhausted memory or
// UsageError comes back as one line, and the parent (this test) goes on.
#include <doctest/doctest.h>

#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "base/errors.h"
#include "base/isolate.h"
#include "base/watchdog.h"
#include "usage_error.h"

using onlab::test::usage_error;

using namespace onlab;

namespace {

IsolateLimits limits(double seconds = 30, size_t memory = 0)
{
    IsolateLimits l;
    l.seconds = seconds;
    l.memory_bytes = memory;
    l.what = "checking file:x.glsl";
    return l;
}

// This process's address space now: the child starts with as much, so a limit is set above it.
size_t address_space_bytes()
{
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "VmSize:") {
            size_t kib = 0;
            status >> kib;
            return kib * 1024;
        }
        status.ignore(1 << 20, '\n');
    }
    FAIL("no VmSize in /proc/self/status");
    return 0;
}

double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

TEST_SUITE("isolate")
{
    TEST_CASE("the child's result comes back byte for byte, a large one included")
    {
        CHECK(run_isolated([] { return std::string("report\n"); }, limits()) == "report\n");
        CHECK(run_isolated([] { return std::string(); }, limits()).empty());
        std::string big(48 << 20, '\0'); // past any pipe's buffer: the parent reads as it comes
        for (size_t i = 0; i < big.size(); ++i)
            big[i] = char(i * 2654435761u >> 24);
        CHECK(run_isolated([&] { return big; }, limits()) == big);
    }

    TEST_CASE("a UsageError in the child comes back with its own message")
    {
        CHECK(usage_error([] {
                  run_isolated([]() -> std::string { throw UsageError("x.glsl:3: no user_brdf"); },
                               limits());
              }) == "x.glsl:3: no user_brdf");
        CHECK_THROWS_WITH_AS(
            run_isolated([]() -> std::string { throw EnvironmentError("no GL 3.3 context"); },
                         limits()),
            "no GL 3.3 context", EnvironmentError);
        CHECK_THROWS_WITH_AS(
            run_isolated([]() -> std::string { throw std::logic_error("a bug"); }, limits()),
            "checking file:x.glsl: a bug", std::runtime_error);
    }

    TEST_CASE("a child that never finishes is killed at the deadline")
    {
        const auto start = std::chrono::steady_clock::now();
        CHECK(usage_error([] {
                  run_isolated(
                      [] {
                          std::this_thread::sleep_for(std::chrono::hours(1));
                          return std::string();
                      },
                      limits(0.3));
              }) == "checking file:x.glsl: no result after 0.3 s (--timeout)");
        CHECK(seconds_since(start) < 30); // generous: the point is that it did not wait an hour
        IsolateLimits l = limits(0.3);
        l.time_option = "--compile-timeout";
        CHECK(usage_error([&] {
                  run_isolated(
                      []() -> std::string {
                          for (;;)
                              std::this_thread::yield();
                      },
                      l);
              }) == "checking file:x.glsl: no result after 0.3 s (--compile-timeout)");
    }

    TEST_CASE("a child that crashes is named with its signal, and the parent goes on")
    {
        CHECK(usage_error([] {
                  run_isolated(
                      []() -> std::string {
                          std::raise(SIGSEGV);
                          return "";
                      },
                      limits());
              }) == "checking file:x.glsl: the driver crashed (signal 11, Segmentation fault)");
        CHECK(usage_error([] { run_isolated([]() -> std::string { std::abort(); }, limits()); }) ==
              "checking file:x.glsl: the driver crashed (signal 6, Aborted)");
        CHECK(usage_error([] { run_isolated([]() -> std::string { std::_Exit(3); }, limits()); }) ==
              "checking file:x.glsl: the driver crashed (exit code 3)");
        CHECK(run_isolated([] { return std::string("still here"); }, limits()) == "still here");
    }

    TEST_CASE("the child runs at nice +10 and ignores SIGTTOU and SIGTTIN (a background group)")
    {
        errno = 0;
        const int parent = ::getpriority(PRIO_PROCESS, 0);
        const std::string child = run_isolated(
            [] {
                errno = 0;
                return std::to_string(::getpriority(PRIO_PROCESS, 0));
            },
            limits());
        CHECK(child == std::to_string(std::min(parent + 10, 19)));
        const auto ignored = [] {
            std::string said;
            for (const int sig : {SIGTTOU, SIGTTIN}) {
                struct sigaction sa {};
                ::sigaction(sig, nullptr, &sa);
                said += sa.sa_handler == SIG_IGN ? "ignored " : "default ";
            }
            return said;
        };
        CHECK(run_isolated(ignored, limits()) == "ignored ignored ");
    }

    TEST_CASE("with SIGCHLD ignored a child's lost status is said to be unknown, not exit code 0")
    {
        struct sigaction old {};
        struct sigaction ign {};
        ign.sa_handler = SIG_IGN;
        ::sigaction(SIGCHLD, &ign, &old);
        const std::string silent =
            usage_error([] { run_isolated([]() -> std::string { std::_Exit(0); }, limits()); });
        const std::string result = run_isolated([] { return std::string("fine"); }, limits());
        ::sigaction(SIGCHLD, &old, nullptr);
        CHECK(silent == "checking file:x.glsl: no result, and its exit status is unknown "
                        "(SIGCHLD ignored?)");
        CHECK(result == "fine"); // a whole result needs no status
    }

    TEST_CASE("a crash far below the limit is a crash, though the parent's peak was near it")
    {
        if (!kIsolateBoundsMemory) {
            MESSAGE("skipped: the sanitizer reserves terabytes of address space (isolate.h)");
            return;
        }
        const size_t limit = (address_space_bytes() / (1 << 20) + 257) << 20;
        // The parent's VmPeak raised past the limit, then its memory given back: fork copies the
        // peak into the child, whose own use stays far below.
        void* big = ::mmap(nullptr, limit, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        REQUIRE(big != MAP_FAILED);
        ::munmap(big, limit);
        CHECK(usage_error([&] {
                  run_isolated(
                      []() -> std::string {
                          std::raise(SIGSEGV);
                          return "";
                      },
                      limits(30, limit));
              }) == "checking file:x.glsl: the driver crashed (signal 11, Segmentation fault)");
    }

    TEST_CASE("a watchdog that fires in the child has printed its line: ReportedError, no second")
    {
        CHECK_THROWS_AS(run_isolated(
                            [] {
                                Watchdog dog(0.1, "file:x.glsl: no result after 0.1 s");
                                std::this_thread::sleep_for(std::chrono::seconds(60));
                                return std::string();
                            },
                            limits()),
                        ReportedError);
    }

    TEST_CASE("a child past its memory limit runs out of memory, by bad_alloc or by a crash")
    {
        if (!kIsolateBoundsMemory) {
            MESSAGE("skipped: the sanitizer reserves terabytes of address space (isolate.h)");
            return;
        }
        const size_t mib = address_space_bytes() / (1 << 20) + 257; // 256 MiB to spare, or so
        const size_t limit = mib << 20;
        const std::string message = "checking file:x.glsl: ran out of memory (limit " +
                                    std::to_string(mib) + " MiB, --memory-limit)";
        const auto grab = [] {
            std::vector<std::unique_ptr<char[]>> blocks;
            for (;;) {
                blocks.emplace_back(new char[16 << 20]);
                blocks.back()[0] = 1;
            }
            return std::string();
        };
        CHECK(usage_error([&] { run_isolated(grab, limits(30, limit)); }) == message);
        // A driver's malloc returns null, and the driver crashes on it rather than say so.
        const auto crash_on_null = []() -> std::string {
            for (;;) {
                void* p = std::malloc(1 << 20);
                if (!p)
                    std::raise(SIGSEGV);
                static_cast<volatile char*>(p)[0] = 1;
            }
        };
        CHECK(usage_error([&] { run_isolated(crash_on_null, limits(30, limit)); }) == message);
        // Under the limit, the same work that allocates a little succeeds.
        CHECK(run_isolated([] { return std::string(64 << 20, 'x'); }, limits(30, limit)).size() ==
              (64u << 20));
    }

    TEST_CASE("the memory limit is given in MiB in the message, with the option that sets it")
    {
        IsolateLimits l = limits(30, size_t(1) << 40); // 1 TiB: above any start
        l.memory_option = "--mem";
        CHECK(usage_error([&] {
                  run_isolated([]() -> std::string { throw std::bad_alloc(); }, l);
              }) == "checking file:x.glsl: ran out of memory (limit 1048576 MiB, --mem)");
    }

    TEST_CASE("a parent with an idle thread, as log4cplus leaves onlab, still gets the result")
    {
        std::mutex m;
        std::unique_lock<std::mutex> hold(m);
        std::thread idle([&] { std::lock_guard<std::mutex> wait(m); });
        CHECK(run_isolated([] { return std::string(1 << 20, 'r'); }, limits()) ==
              std::string(1 << 20, 'r'));
        hold.unlock();
        idle.join();
    }

    TEST_CASE("the child's llvmpipe has at most 8 threads, or the LP_NUM_THREADS given")
    {
        const char* given = std::getenv("LP_NUM_THREADS");
        const std::string saved = given ? given : "";
        const auto childs = [] {
            const char* v = std::getenv("LP_NUM_THREADS");
            return std::string(v ? v : "unset");
        };
        ::unsetenv("LP_NUM_THREADS");
        const std::string chosen = run_isolated(childs, limits());
        CHECK((chosen >= "1" && chosen <= "8" && chosen.size() == 1));
        CHECK(std::getenv("LP_NUM_THREADS") == nullptr); // the parent's environment untouched
        ::setenv("LP_NUM_THREADS", "3", 1);
        CHECK(run_isolated(childs, limits()) == "3");
        if (given)
            ::setenv("LP_NUM_THREADS", saved.c_str(), 1);
        else
            ::unsetenv("LP_NUM_THREADS");
    }
}
