#include "base/process_usage.h"

#include <fstream>
#include <string>

#include <sys/resource.h>

namespace onlab {

ResidentMemory resident_memory()
{
    std::ifstream status("/proc/self/status");
    ResidentMemory r;
    std::string key, unit;
    double kib = 0;
    while (status >> key) {
        if (key == "RssAnon:" && status >> kib >> unit)
            r.anonymous = kib / 1024;
        else if (key == "RssFile:" && status >> kib >> unit)
            r.file = kib / 1024;
        else if (key == "RssShmem:" && status >> kib >> unit)
            r.shared = kib / 1024;
        else
            status.ignore(1 << 20, '\n');
    }
    return r;
}

namespace {

rusage self_usage()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u;
}

} // namespace

double cpu_seconds()
{
    const rusage u = self_usage();
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

long minor_page_faults() { return self_usage().ru_minflt; }

} // namespace onlab
