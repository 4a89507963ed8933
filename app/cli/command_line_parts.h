// The pieces of the CLI11 tree (command_line.cpp) kept in files of their own: each option's
// kind as --help names it, the models' help text, and the subcommands that evaluate models away
// from the renderer (command_line_offline.cpp).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "cli/command_line.h"

namespace onlab::detail {

// Each option's value is named by its kind in --help (CLI11 says TEXT for every string).
inline const char* const kNumber = "NUMBER"; // a real number
inline const char* const kCount = "N";       // a whole number
inline const char* const kSize = "WxH";      // WIDTHxHEIGHT in pixels
inline const char* const kList = "LIST";     // comma-separated
inline const char* const kPath = "PATH";     // a file written, or read
inline const char* const kModel = "MODEL";

std::string model_help();

CLI::App* add_albedo(CLI::App& app, AlbedoArgs& a);
CLI::App* add_truth(CLI::App& app, TruthArgs& t);
CLI::App* add_plot(CLI::App& app, PlotArgs& p);

} // namespace onlab::detail
