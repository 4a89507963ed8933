// base/coverage.h: no-ops unless ONLAB_COVERAGE_BUILD.
#include "base/coverage.h"

#include <sys/resource.h>

#ifdef ONLAB_COVERAGE_BUILD
extern "C" void __gcov_dump();
#endif

namespace onlab {

void lift_file_size_cap()
{
#ifdef ONLAB_COVERAGE_BUILD
    rlimit r{};
    if (::getrlimit(RLIMIT_FSIZE, &r) == 0 && r.rlim_cur != r.rlim_max) {
        r.rlim_cur = r.rlim_max;
        ::setrlimit(RLIMIT_FSIZE, &r);
    }
#endif
}

void dump_coverage()
{
#ifdef ONLAB_COVERAGE_BUILD
    lift_file_size_cap();
    __gcov_dump();
#endif
}

} // namespace onlab
