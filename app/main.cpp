// onlab's entry point: runs the command line and turns errors into one line and an exit code.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "base/coverage.h"
#include "base/errors.h"
#include "cli/run_cli.h"

int main(int argc, char** argv)
{
    // Coverage builds: a test's file-size cap lifted before gcov writes the counters at exit.
    std::atexit(onlab::lift_file_size_cap);
    try {
        return onlab::run_cli(argc, argv);
    } catch (const onlab::UsageError& e) {
        std::fprintf(stderr, "onlab: %s\n", e.what());
        return 2;
    } catch (const onlab::EnvironmentError& e) {
        std::fprintf(stderr, "onlab: %s\n", e.what());
        return 2;
    } catch (const onlab::ReportedError&) {
        return 2; // its one line is on stderr already (base/isolate.h)
    } catch (const std::exception& e) {
        std::fprintf(stderr, "onlab: internal error: %s\n", e.what());
        return 1;
    }
}
