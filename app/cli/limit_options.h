// The bounds on a user's shader as options: source size, include depth, compile time,
// evaluation time, memory, and the whole check's deadline; each with its default in --help.
#pragma once

#include <cstddef>
#include <string>

#include <CLI/CLI.hpp>

#include "base/isolate.h"
#include "user/user_shader.h"

namespace onlab {

// --max-source-size, --max-include-depth, --compile-timeout, --eval-timeout, --memory-limit,
// written into `limits` as CLI11 parses them (a bad value: UsageError naming the option).
void add_limit_options(CLI::App* sub, UserLimits& limits);

// --timeout SECONDS: the whole isolated run's wall clock (base/isolate.h), default
// kDefaultTimeoutSeconds.
void add_timeout_option(CLI::App* sub, double& seconds);

// "4G", "512M", "64K", "1048576" (bytes): binary units (K = 1024; T too), an optional "iB" or "B"
// after the letter. Refused outside [min, max] bytes.
std::size_t parse_byte_size(const std::string& option, const std::string& text, std::size_t min,
                            std::size_t max);
// Seconds: a finite number above 0 and at most 1e6.
double parse_seconds(const std::string& option, const std::string& text);

// "1 MiB", "4 GiB", "1536 KiB", "100 B": the largest binary unit that divides it.
std::string byte_size_text(std::size_t bytes);

} // namespace onlab
