// Coverage builds only (ONLAB_COVERAGE_BUILD): gcov's counters written now, before an _exit that
// skips the exit handlers that would write them, with a file-size cap lifted first. A test caps
// the writes of a process (RLIMIT_FSIZE, the full disk's code path) and the process's .gcda files
// are written at its end: cut short, they spoil the counts of every later run ("Merge mismatch").
// Elsewhere both are no-ops.
#pragma once

#ifdef ONLAB_COVERAGE_BUILD
#include <sys/resource.h>

extern "C" void __gcov_dump();
#endif

namespace onlab {

// The soft file-size limit raised to the hard one (which the tests leave as it was).
inline void lift_file_size_cap()
{
#ifdef ONLAB_COVERAGE_BUILD
    rlimit r{};
    if (::getrlimit(RLIMIT_FSIZE, &r) == 0 && r.rlim_cur != r.rlim_max) {
        r.rlim_cur = r.rlim_max;
        ::setrlimit(RLIMIT_FSIZE, &r);
    }
#endif
}

inline void dump_coverage()
{
#ifdef ONLAB_COVERAGE_BUILD
    lift_file_size_cap();
    __gcov_dump();
#endif
}

} // namespace onlab
