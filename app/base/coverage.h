// Coverage builds only (ONLAB_COVERAGE_BUILD): gcov's counters written now, before an _exit that
// skips the exit handlers that would write them, with a file-size cap lifted first. A test caps
// the writes of a process (RLIMIT_FSIZE, the full disk's code path) and the process's .gcda files
// are written at its end: cut short, they spoil the counts of every later run ("Merge mismatch").
// Elsewhere both are no-ops.
#pragma once

namespace onlab {

// The soft file-size limit raised to the hard one (which the tests leave as it was).
void lift_file_size_cap();

// The counters out now, the cap lifted first.
void dump_coverage();

} // namespace onlab
