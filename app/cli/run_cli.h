// The onlab command line: argv parsed (cli/command_line.h), then the subcommand it names run.
#pragma once

namespace onlab {

// Parses and runs; throws UsageError / EnvironmentError for main() to report.
int run_cli(int argc, char** argv);

} // namespace onlab
