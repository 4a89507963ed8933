// The onlab command line: subcommands render, eval, lut.
#pragma once

namespace onlab {

// Parses and runs; throws UsageError / EnvironmentError for main() to report.
int run_cli(int argc, char** argv);

} // namespace onlab
