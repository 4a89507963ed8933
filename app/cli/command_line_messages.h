// What onlab says about argv where CLI11's own words would leave a user guessing: --help's option
// lines, a bad first word (none, an unknown subcommand, an option before the subcommand), an
// unknown option with the one most likely meant, and empty values.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/command_line.h"

namespace onlab {

using Subcommands = std::vector<std::pair<Command, CLI::App*>>;

// --help's lines: "--size WxH   frame size in pixels (default: 1280x720)". CLI11 2.1 writes
// "--size WxH=1280x720", which pushes a long default ("--models LIST=lambert,on-full,...") into
// the column of names; onlab's options use no CLI11 feature that the line would show beyond these.
class HelpFormatter : public CLI::Formatter {
  public:
    std::string make_option_opts(const CLI::Option* opt) const override
    {
        return opt->get_type_size() != 0 && !opt->get_type_name().empty()
                   ? " " + opt->get_type_name()
                   : "";
    }
    std::string make_option_desc(const CLI::Option* opt) const override
    {
        const std::string& d = opt->get_default_str();
        return opt->get_description() + (d.empty() ? "" : " (default: " + d + ")");
    }
};

// Throws UsageError for a bare onlab (listing the subcommands), an unknown subcommand (with the
// closest one) or an option before the subcommand other than --help and --version; checked before
// CLI11 parses, which answers all of them "A subcommand is required".
void refuse_bad_first_word(int argc, const char* const* argv, const Subcommands& subs);

// The message for CLI11's ExtrasError ("The following arguments were not expected: 0.5 --sigma"):
// the first word of argv that the subcommand could not place, named, with the option most likely
// meant ("unknown option '--sigma' of render (did you mean '--sigmas'?) ..."); `fallback` (CLI11's
// words) when every word has its place.
std::string explain_extras(int argc, const char* const* argv, const Subcommands& subs,
                           const std::string& fallback);

// Throws UsageError for an option given an empty value: bad input, not "use the default".
void refuse_empty_values(const CLI::App& app);

} // namespace onlab
