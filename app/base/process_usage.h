// What this process uses of the machine, as the kernel counts it: its resident memory by kind,
// its CPU time and its minor page faults (every thread). The window's --resources and
// --idle-seconds print the first two; the bench's timing window counts the faults.
#pragma once

namespace onlab {

// The resident set in MiB, from /proc/self/status (0 where unknown): the anonymous part (the
// heap, what a leak grows), the file-backed part (mapped files: libraries, and Mesa's shader
// cache, whose pages the kernel may drop at will) and shared memory (the X server's images).
struct ResidentMemory {
    double anonymous = 0, file = 0, shared = 0;
    double total() const { return anonymous + file + shared; }
};
ResidentMemory resident_memory();

// User and system CPU seconds of every thread so far (getrusage).
double cpu_seconds();

// Minor page faults of every thread so far (getrusage): memory the kernel mapped in on first use.
long minor_page_faults();

} // namespace onlab
