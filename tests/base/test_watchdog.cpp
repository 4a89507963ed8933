// base/watchdog.h: silent and cheap when its scope ends in time; one line and exit code 2 when
// it does not, even while the watched thread is stuck.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <thread>

#include "base/watchdog.h"
#include "support.h"

using namespace onlab;

namespace {

int threads_now()
{
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "Threads:") {
            int n = 0;
            status >> n;
            return n;
        }
        status.ignore(1 << 20, '\n');
    }
    return -1;
}

struct Ended {
    int status;
    std::string err;
};

// Runs body() in a forked child with its stderr on a pipe: how the child ended, what it wrote.
template <typename F> Ended in_child(F&& body)
{
    int fds[2];
    REQUIRE(::pipe(fds) == 0);
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        ::dup2(fds[1], STDERR_FILENO);
        ::close(fds[0]);
        body();
        test::exit_child(0);
    }
    ::close(fds[1]);
    Ended e{0, ""};
    char buf[256];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
        e.err.append(buf, size_t(n));
    ::close(fds[0]);
    REQUIRE(::waitpid(pid, &e.status, 0) == pid);
    return e;
}

} // namespace

TEST_SUITE("watchdog")
{
    TEST_CASE("a watchdog whose scope ends in time says nothing and joins its thread")
    {
        // ThreadSanitizer starts a thread of its own with the first thread: that one first.
        std::thread([] {}).join();
        const int before = threads_now();
        {
            Watchdog dog(60, "never printed");
            CHECK(threads_now() == before + 1);
        }
        CHECK(threads_now() == before);
    }

    TEST_CASE("zero, negative and infinite deadlines disarm it: no thread")
    {
        std::thread([] {}).join(); // as above
        const int before = threads_now();
        for (const double s : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::quiet_NaN()}) {
            Watchdog dog(s, "never printed");
            CHECK(threads_now() == before);
        }
    }

    TEST_CASE("past its deadline it prints its one line and ends the process with exit code 2")
    {
        const auto start = std::chrono::steady_clock::now();
        const Ended e = in_child([] {
            Watchdog dog(0.2, "file:loop.glsl: no result after 0.2 s (--eval-timeout)");
            std::this_thread::sleep_for(std::chrono::seconds(60)); // stuck, as in a driver
        });
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        REQUIRE(WIFEXITED(e.status));
        CHECK(WEXITSTATUS(e.status) == 2);
        CHECK(e.err == "onlab: file:loop.glsl: no result after 0.2 s (--eval-timeout)\n");
        CHECK(seconds < 30); // a generous bound: the point is that it did not sleep for 60 s
    }

    TEST_CASE("the innermost of nested watchdogs fires first, and an ended outer one stays quiet")
    {
        const Ended e = in_child([] {
            {
                Watchdog quiet(0.05, "the ended one");
            }
            Watchdog outer(30, "outer");
            Watchdog inner(0.2, "inner");
            std::this_thread::sleep_for(std::chrono::seconds(60));
        });
        REQUIRE(WIFEXITED(e.status));
        CHECK(WEXITSTATUS(e.status) == 2);
        CHECK(e.err == "onlab: inner\n");
    }

    TEST_CASE("arming and ending a watchdog costs tens of microseconds (figure printed)")
    {
        constexpr int n = 2000;
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < n; ++i)
            Watchdog dog(60, "never printed");
        const double us =
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                .count() /
            n;
        MESSAGE("one watchdog armed and ended: " << us << " us");
        CHECK(us < 10000); // 10 ms: only a broken join (waiting out its deadline) is this slow
    }
}
