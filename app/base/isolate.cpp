// base/isolate.h: fork, limits in the child, a pipe for the result, a shared page for the
// child's last words (which signal, how much address space, whether operator new failed).
#include "base/isolate.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <optional>
#include <stdexcept>
#include <thread>

#include "base/coverage.h"
#include "base/errors.h"
#include "base/fd.h"
#include "base/format.h"
#include "base/parse.h"

namespace onlab {

namespace {

using Clock = std::chrono::steady_clock;

// Written by the child's fatal-signal and operator-new handlers into a page shared with the
// parent, which reads it after the child is gone: a pipe could hold half a result by then.
struct CrashRecord {
    volatile std::sig_atomic_t signal;
    volatile long peak_kib;      // the child's VmPeak when the signal came
    volatile long fork_peak_kib; // its VmPeak at the fork: the parent's, which fork copies
    volatile long fork_size_kib; // its VmSize then: what the limit must leave room above
    volatile std::sig_atomic_t new_failed; // operator new found no memory at least once
};

// The one global: a signal handler can reach nothing else. Set in the child only.
CrashRecord* g_record = nullptr;

// VmPeak (or `key`, "VmSize:") from /proc/self/status with system calls only (async-signal-safe:
// no malloc, no stdio, as the signal may have come inside either); -1 if it cannot be read.
long peak_kib_now(const char* key = "VmPeak:")
{
    char buf[8192];
    const int fd = ::open("/proc/self/status", O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return -1;
    const ssize_t n = ::read(fd, buf, sizeof buf - 1);
    ::close(fd);
    if (n <= 0)
        return -1;
    buf[n] = '\0';
    const char* p = std::strstr(buf, key);
    if (!p)
        return -1;
    p += std::strlen(key);
    while (*p == ' ' || *p == '\t')
        ++p;
    long kib = 0;
    for (; *p >= '0' && *p <= '9'; ++p)
        kib = kib * 10 + (*p - '0');
    return kib;
}

void on_fatal_signal(int sig)
{
    if (g_record) {
        g_record->peak_kib = peak_kib_now();
        g_record->signal = sig;
    }
    // SA_RESETHAND made the action the default again: the raised signal, delivered when this
    // returns, ends the child with it, so the parent sees the real signal.
    ::raise(sig);
}

void on_new_failure()
{
    if (g_record)
        g_record->new_failed = 1;
    throw std::bad_alloc();
}

// The handlers run on a stack of their own: a driver that overflows its stack (a compiler
// recursing through a deeply nested shader) leaves none for them.
void install_child_handlers()
{
    constexpr size_t kStack = 64 * 1024;
    void* stack =
        ::mmap(nullptr, kStack, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (stack != MAP_FAILED) {
        stack_t ss{};
        ss.ss_sp = stack;
        ss.ss_size = kStack;
        ::sigaltstack(&ss, nullptr);
    }
    struct sigaction sa {};
    sa.sa_handler = on_fatal_signal;
    sa.sa_flags = SA_RESETHAND | SA_ONSTACK;
    sigemptyset(&sa.sa_mask);
    for (const int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGILL, SIGFPE})
        ::sigaction(sig, &sa, nullptr);
    std::set_new_handler(on_new_failure);
}

// The child: limits, then work, then one tag byte and the payload on the pipe.
// R result, U UsageError, E EnvironmentError, M out of memory, X another exception.
[[noreturn]] void run_child(const std::function<std::string()>& work, const IsolateLimits& limits,
                            int fd, CrashRecord* record, pid_t parent)
{
    record->fork_peak_kib = peak_kib_now(); // before the child's own work
    record->fork_size_kib = peak_kib_now("VmSize:");
    ::setpgid(0, 0); // killed as a group on timeout
    // A group of its own is a background one: on a terminal with tostop, its output (or a read)
    // would stop it until the deadline.
    ::signal(SIGTTOU, SIG_IGN);
    ::signal(SIGTTIN, SIG_IGN);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL); // and with the parent (Ctrl-C reaches the parent's group)
    if (::getppid() != parent)
        ::_exit(1); // the parent died before prctl: nobody waits for a result
    errno = 0;
    (void)!::nice(10);
    // llvmpipe starts a thread a core, each with an 8 MiB stack counted in RLIMIT_AS: at most 8,
    // so that the address space a check needs does not grow with the machine (a user's own
    // LP_NUM_THREADS stays). Its images do not depend on the count.
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    ::setenv("LP_NUM_THREADS", std::to_string(std::min(cores, 8u)).c_str(), 0);
    // Mesa's on-disk shader cache (~/.cache/mesa_shader_cache) would keep entries for every
    // stranger's shader, a few a shader, piling up on a reused CI runner; the cache buys nothing
    // for a shader compiled once. Read when work() makes its context, so set here; overriding a
    // user's own setting, as the child's programs are the user's shaders.
    ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    g_record = record;
    install_child_handlers();
    if (kIsolateBoundsMemory && limits.memory_bytes > 0) {
        const rlimit rl{limits.memory_bytes, limits.memory_bytes}; // the hard one too: no way back
        ::setrlimit(RLIMIT_AS, &rl);
    }
    char tag = 'R';
    std::string payload;
    try {
        payload = work();
    } catch (const UsageError& e) {
        tag = 'U', payload = e.what();
    } catch (const EnvironmentError& e) {
        tag = 'E', payload = e.what();
    } catch (const std::bad_alloc&) {
        tag = 'M', payload.clear();
    } catch (const std::exception& e) {
        tag = 'X', payload = e.what();
    } catch (...) {
        tag = 'X', payload = "an exception that is not a std::exception";
    }
    std::cout.flush(); // what work printed; the parent flushed its own before the fork
    std::fflush(nullptr);
    write_all(fd, &tag, 1);
    write_all(fd, payload.data(), payload.size());
    dump_coverage(); // coverage builds only: the counters this process ran
    ::_exit(0);      // no atexit handlers, no static destructors: they belong to the parent
}

// The child until it is reaped: killed (with its group) and reaped if the parent leaves early.
class Child {
  public:
    explicit Child(pid_t pid) : pid_(pid) {}
    ~Child()
    {
        if (pid_ > 0)
            kill_and_reap();
    }
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;

    // Its wait status if it has exited, without blocking; nullopt while it runs.
    std::optional<int> exited()
    {
        int status = 0;
        const pid_t r = ::waitpid(pid_, &status, WNOHANG);
        if (r == pid_ || (r < 0 && errno != EINTR)) { // ECHILD: reaped elsewhere, status unknown
            known_ = r == pid_;
            pid_ = -1;
            return status;
        }
        return std::nullopt;
    }
    void kill_and_reap()
    {
        if (pid_ <= 0)
            return;             // reaped already: kill(-(-1)) would signal every process we may
        ::kill(-pid_, SIGKILL); // the group, in case it made processes of its own
        ::kill(pid_, SIGKILL);  // and itself, in case it had not made its group yet
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
        pid_ = -1;
    }

    // False after ECHILD: the kernel reaped it (SIGCHLD ignored) and its status is lost.
    bool status_known() const { return known_; }

  private:
    pid_t pid_;
    bool known_ = true;
};

// Reads the pipe to its end, or until the deadline: whether the end came first.
bool read_to_end(int fd, std::string& bytes, bool bounded, Clock::time_point deadline)
{
    for (;;) {
        int wait_ms = -1;
        if (bounded) {
            const auto left = std::chrono::duration<double, std::milli>(deadline - Clock::now());
            if (left.count() <= 0)
                return false;
            wait_ms = static_cast<int>(std::min(std::ceil(left.count()), double(INT_MAX)));
        }
        pollfd p{fd, POLLIN, 0};
        const int r = ::poll(&p, 1, wait_ms);
        if (r < 0 && errno != EINTR)
            throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
        if (r <= 0)
            continue;
        char buf[1 << 16];
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && (errno == EINTR || errno == EAGAIN))
            continue;
        if (n <= 0)
            return true; // end of file (or an error that is one): the child closed its end
        bytes.append(buf, static_cast<size_t>(n));
    }
}

// The pipe's end comes at the child's exit, a moment before waitpid can see it: its wait status,
// or nullopt at the deadline.
std::optional<int> wait_exit(Child& child, bool bounded, Clock::time_point deadline)
{
    for (;;) {
        if (const std::optional<int> status = child.exited())
            return status;
        if (bounded && Clock::now() >= deadline)
            return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

[[noreturn]] void out_of_memory(const IsolateLimits& limits)
{
    const double mib = double(limits.memory_bytes) / (1 << 20);
    const std::string shown = format_text(mib >= 100 ? "%.0f" : "%.3g", mib); // no 1.04858e+06
    throw UsageError(limits.what + ": ran out of memory (limit " + shown + " MiB, " +
                     limits.memory_option + ")");
}

bool memory_ran_out(const CrashRecord& record, const IsolateLimits& limits)
{
    if (record.new_failed)
        return true;
    // A driver's malloc that finds no memory returns null, and the driver may crash on it
    // rather than report it: a crash with the peak near the limit is taken for that.
    const double limit_kib = double(limits.memory_bytes) / 1024;
    // VmPeak starts at the parent's: the child's own peak is known only where it rose above it.
    return kIsolateBoundsMemory && limits.memory_bytes > 0 && record.peak_kib >= 0 &&
           record.peak_kib > record.fork_peak_kib && double(record.peak_kib) >= limit_kib * 7 / 8;
}

// What the child's end says: its result, or the error it stands for.
std::string verdict(const std::string& bytes, int status, bool known, const CrashRecord& record,
                    const IsolateLimits& limits)
{
    if (!known && bytes.empty())
        throw UsageError(limits.what + ": no result, and its exit status is unknown (SIGCHLD "
                                       "ignored?)");
    if (WIFSIGNALED(status)) {
        if (memory_ran_out(record, limits))
            out_of_memory(limits);
        const int sig = WTERMSIG(status);
        const char* name = ::strsignal(sig);
        throw UsageError(limits.what + ": the driver crashed (signal " + std::to_string(sig) +
                         (name ? std::string(", ") + name : std::string()) + ")");
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == 2 && bytes.empty())
        throw ReportedError(limits.what + ": the child reported its error on stderr");
    if (code != 0 || bytes.empty()) {
        if (record.new_failed)
            out_of_memory(limits);
        throw UsageError(limits.what + ": the driver crashed (exit code " + std::to_string(code) +
                         ")");
    }
    const std::string payload = bytes.substr(1);
    switch (bytes[0]) {
    case 'R': return payload;
    case 'U': throw UsageError(payload);
    case 'E':
        // A limit that leaves no room above what the child had at the fork fails its first
        // mapping: the library reporting it (a context it could not make) is short of memory.
        if (kIsolateBoundsMemory && limits.memory_bytes > 0 && record.fork_size_kib >= 0 &&
            double(record.fork_size_kib) * 1024 >= double(limits.memory_bytes) * 7 / 8)
            out_of_memory(limits);
        throw EnvironmentError(payload);
    case 'M': out_of_memory(limits);
    default: throw std::runtime_error(limits.what + ": " + payload);
    }
}

} // namespace

std::string run_isolated(const std::function<std::string()>& work, const IsolateLimits& limits)
{
    void* page = ::mmap(nullptr, sizeof(CrashRecord), PROT_READ | PROT_WRITE,
                        MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (page == MAP_FAILED)
        throw EnvironmentError(limits.what + ": no memory to start a child process");
    auto* record = new (page) CrashRecord{0, -1, -1, 0};
    struct Unmap {
        void* p;
        ~Unmap() { ::munmap(p, sizeof(CrashRecord)); }
    } unmap{page};

    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw EnvironmentError(limits.what + ": cannot make a pipe: " + std::strerror(errno));
    std::cout.flush(); // else the child's copy of the buffers would print them twice
    std::fflush(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]), ::close(fds[1]);
        throw EnvironmentError(limits.what + ": cannot fork: " + std::strerror(errno));
    }
    if (pid == 0) {
        ::close(fds[0]);
        run_child(work, limits, fds[1], record, parent);
    }
    ::close(fds[1]);
    ::setpgid(pid, pid); // as the child does: whichever runs first, the group exists for kill
    Child child(pid);
    const UniqueFd close_read(fds[0]);

    const bool bounded = limits.seconds > 0 && std::isfinite(limits.seconds);
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(std::min(limits.seconds, 1e9)));
    std::string bytes;
    const std::optional<int> status = read_to_end(fds[0], bytes, bounded, deadline)
                                          ? wait_exit(child, bounded, deadline)
                                          : std::nullopt;
    if (!status) {
        child.kill_and_reap();
        throw UsageError(limits.what + ": no result after " + format_number(limits.seconds) +
                         " s (" + limits.time_option + ")");
    }
    return verdict(bytes, *status, child.status_known(), *record, limits);
}

} // namespace onlab
