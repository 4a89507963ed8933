// File descriptors with system calls only: a closer for every path out, and a write that finishes
// (shared by the isolated child, the watchdog and the shader loader).
#pragma once

#include <cstddef>

namespace onlab {

// Closes the descriptor (if >= 0) when the scope ends.
struct UniqueFd {
    int fd = -1;
    explicit UniqueFd(int f) : fd(f) {}
    ~UniqueFd();
    // Hands the descriptor over (to a close whose result is checked): no longer closed here.
    int release()
    {
        const int f = fd;
        fd = -1;
        return f;
    }
    UniqueFd(const UniqueFd&) = delete;
    UniqueFd& operator=(const UniqueFd&) = delete;
};

// write(2) until all `size` bytes are out, retrying on EINTR; gives up silently when the other
// end is gone or full (nobody is left to tell). Async-signal-safe: no allocation, no locks.
void write_all(int fd, const char* data, size_t size);

} // namespace onlab
