// The subcommand argv names, run with its options.
#include "cli/run_cli.h"

#include "cli/command_line.h"
#include "cli/version.h"

namespace onlab {

int run_cli(int argc, char** argv)
{
    const CommandLine cl = parse_command_line(argc, argv);
    switch (cl.command) {
    case Command::help: return cl.help_exit;
    case Command::version: return run_version();
    case Command::render: return run_render(cl.render, cl.platform);
    case Command::window: return run_window_command(cl.window);
    case Command::eval: return run_eval(cl.eval, cl.platform);
    case Command::compare: return run_compare(cl.compare, cl.platform);
    case Command::bench: return run_bench_command(cl.bench, cl.platform);
    case Command::stability: return run_stability(cl.stability, cl.platform);
    case Command::lut: return run_lut(cl.lut);
    case Command::albedo: return run_albedo(cl.albedo);
    case Command::truth: return run_truth(cl.truth);
    case Command::plot: return run_plot(cl.plot);
    case Command::check: return run_check(cl.check);
    }
    return 1; // unreachable: every Command is handled above
}

} // namespace onlab
