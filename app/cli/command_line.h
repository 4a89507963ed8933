// The command line's grammar: every subcommand and its options, declared in one place
// (command_line.cpp), and argv parsed into the subcommands' argument structs without running any.
#pragma once

#include <iostream>
#include <string>

#include "cli/bench_stability_lut.h"
#include "cli/check.h"
#include "cli/energy.h"
#include "cli/eval_compare.h"
#include "cli/plot.h"
#include "cli/render_window.h"

namespace onlab {

enum class Command {
    help,
    version,
    render,
    window,
    eval,
    compare,
    bench,
    stability,
    lut,
    albedo,
    truth,
    plot,
    check
};

// What argv asked for: the subcommand, and its options as given (those of the other subcommands
// keep their defaults).
struct CommandLine {
    Command command = Command::help;
    int help_exit = 0;    // Command::help: the exit code once the help is printed
    std::string platform; // --platform of render, eval, compare, bench, stability ("": default)
    RenderArgs render;
    WindowCliArgs window;
    EvalArgs eval;
    CompareArgs compare;
    BenchArgs bench;
    StabilityArgs stability;
    LutArgs lut;
    AlbedoArgs albedo;
    TruthArgs truth;
    PlotArgs plot;
    CheckArgs check;
};

// argv[0] is the program. --help (of onlab or of a subcommand) is printed to `help` and gives
// Command::help. Throws UsageError for anything CLI11 refuses, an unknown subcommand, or an
// option given an empty value; the values themselves are checked by each subcommand.
CommandLine parse_command_line(int argc, const char* const* argv, std::ostream& help = std::cout);

} // namespace onlab
