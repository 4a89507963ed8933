// Helpers of tests/e2e/test_output_safety.cpp: the faults a write can meet (a full tmpfs, a file
// size limit), a device to refuse, and the names a folder holds.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <doctest/doctest.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "support.h"

namespace onlab::test {

inline std::string reason(int error) { return std::generic_category().message(error); }

// The names in `dir`, sorted, `.`-files included (a temporary left behind shows).
inline std::set<std::string> names_in(const std::filesystem::path& dir)
{
    std::set<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        names.insert(e.path().filename().string());
    return names;
}

// A 64 KiB tmpfs mounted at `path` for the test's length (root with CAP_SYS_ADMIN, as CI runs),
// then filled to the last page after the old files are put in it: every write then fails with
// ENOSPC, as on a full disk. mounted() is false where mount(2) is refused.
class FullDisk {
  public:
    explicit FullDisk(const std::filesystem::path& path) : path_(path)
    {
        std::filesystem::create_directories(path_);
        mounted_ = ::mount("tmpfs", path_.c_str(), "tmpfs", 0, "size=64k") == 0;
        why_ = mounted_ ? "" : reason(errno);
    }
    ~FullDisk()
    {
        if (mounted_)
            ::umount2(path_.c_str(), MNT_DETACH);
    }
    bool mounted() const { return mounted_; }
    const std::string& why() const { return why_; }
    // Fills what space is left with one file, `.filler`.
    void fill() const
    {
        const int fd = ::open((path_ / ".filler").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const std::string block(4096, 'f');
        while (::write(fd, block.data(), block.size()) > 0) {
        }
        const char one = 'f'; // the last partial page
        while (::write(fd, &one, 1) > 0) {
        }
        ::close(fd);
    }

  private:
    std::filesystem::path path_;
    bool mounted_ = false;
    std::string why_;
};

// Runs build/onlab with `args` in `dir`, its writes to files stopped at `bytes` (RLIMIT_FSIZE,
// SIGXFSZ ignored, so that a write past it fails with EFBIG: a fault any user can inject, through
// the same code as a full disk's). Standard output and error come back through pipes, which the
// limit does not touch.
inline RunResult run_capped(const std::filesystem::path& dir, const std::vector<std::string>& args,
                            rlim_t bytes)
{
    int out[2], err[2];
    REQUIRE(pipe2(out, O_CLOEXEC) == 0);
    REQUIRE(pipe2(err, O_CLOEXEC) == 0);
    std::vector<std::string> argv_text{ONLAB_EXE};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) { // only async-signal-safe calls until exec
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit cap{};
        getrlimit(RLIMIT_FSIZE, &cap);
        cap.rlim_cur = bytes; // the soft limit: the coverage build lifts it to write its counters
        const int in = ::open("/dev/null", O_RDONLY);
        if (setrlimit(RLIMIT_FSIZE, &cap) != 0 || chdir(dir.c_str()) != 0 || in < 0 ||
            dup2(in, 0) < 0 || dup2(out[1], 1) < 0 || dup2(err[1], 2) < 0)
            _exit(125);
        execv(argv[0], argv.data());
        _exit(126);
    }
    close(out[1]);
    close(err[1]);
    RunResult r{-1, "", ""};
    pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
    std::string* text[2] = {&r.out, &r.err};
    int open_ends = 2;
    while (open_ends > 0 && poll(fds, 2, -1) > 0)
        for (int k = 0; k < 2; ++k)
            if (fds[k].fd >= 0 && fds[k].revents != 0) {
                char buf[4096];
                const ssize_t n = read(fds[k].fd, buf, sizeof buf);
                if (n > 0) {
                    text[k]->append(buf, size_t(n));
                } else {
                    close(fds[k].fd);
                    fds[k].fd = -1;
                    --open_ends;
                }
            }
    int status = 0;
    waitpid(pid, &status, 0);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

// A character device to refuse: a null device made in `dir` where mknod is allowed (root), else
// /dev/null itself (which a user who is not root cannot replace). Never the machine's own where
// the test could replace it: were the refusal lost, a run as root would turn /dev/null into a
// regular file for every process on the machine.
inline std::string test_null_device(const std::filesystem::path& dir)
{
    const std::filesystem::path own = dir / "null";
    return ::mknod(own.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0 ? own.string() : "/dev/null";
}

} // namespace onlab::test
