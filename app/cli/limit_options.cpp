// The bounds on a user's shader as options (cli/limit_options.h).
#include "cli/limit_options.h"

#include <cctype>
#include <cmath>
#include <utility>

#include "base/errors.h"
#include "base/format.h"
#include "base/parse.h"

namespace onlab {

namespace {

constexpr std::size_t kKiB = 1024, kMiB = kKiB << 10, kGiB = kMiB << 10, kTiB = kGiB << 10;

[[noreturn]] void bad(const std::string& option, const std::string& text, const std::string& why)
{
    throw UsageError(option + " '" + printable(text) + "': " + why);
}

// The unit after the number: 1 for none or "B", else K, M, G with an optional "iB" or "B".
std::size_t unit_of(const std::string& suffix)
{
    if (suffix.empty() || suffix == "B")
        return 1;
    std::string rest = suffix.substr(1);
    for (char& c : rest)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    if (!rest.empty() && rest != "b" && rest != "ib")
        return 0;
    switch (suffix[0]) {
    case 'K':
    case 'k': return kKiB;
    case 'M':
    case 'm': return kMiB;
    case 'G':
    case 'g': return kGiB;
    case 'T':
    case 't': return kTiB;
    default: return 0;
    }
}

} // namespace

std::string byte_size_text(std::size_t bytes)
{
    for (const auto& [unit, name] :
         {std::pair{kTiB, "TiB"}, {kGiB, "GiB"}, {kMiB, "MiB"}, {kKiB, "KiB"}})
        if (bytes >= unit && bytes % unit == 0)
            return std::to_string(bytes / unit) + " " + name;
    return std::to_string(bytes) + " B";
}

std::size_t parse_byte_size(const std::string& option, const std::string& text, std::size_t min,
                            std::size_t max)
{
    const std::string why = "expected a size from " + byte_size_text(min) + " to " +
                            byte_size_text(max) + ", in bytes or with K, M, G or T (binary: 4G)";
    size_t end = 0;
    while (end < text.size() &&
           (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.'))
        ++end;
    const std::size_t unit = unit_of(text.substr(end));
    const std::optional<double> number = parse_finite(text.substr(0, end));
    if (end == 0 || unit == 0 || !number)
        bad(option, text, why);
    const double bytes = std::round(*number * double(unit));
    if (bytes < double(min) || bytes > double(max))
        bad(option, text, why);
    return static_cast<std::size_t>(bytes);
}

double parse_seconds(const std::string& option, const std::string& text)
{
    const std::optional<double> s = parse_finite(text);
    if (!s || *s <= 0 || *s > 1e6)
        bad(option, text, "expected seconds above 0, at most 1e6");
    return *s;
}

void add_limit_options(CLI::App* sub, UserLimits& limits)
{
    const UserLimits d; // the defaults, for the help texts: stated where they are set
    sub->add_option_function<std::string>(
           "--max-source-size",
           [&limits](const std::string& t) {
               limits.max_source_bytes = parse_byte_size("--max-source-size", t, kKiB, kGiB);
           },
           "the most source a user's shader may have, its includes counted (default " +
               byte_size_text(d.max_source_bytes) + ")")
        ->type_name("SIZE");
    sub->add_option_function<std::string>(
           "--max-include-depth",
           [&limits](const std::string& t) {
               limits.max_include_depth = parse_whole("--max-include-depth", t, 0, 256);
           },
           "how deep a user's #include may nest (default " + std::to_string(d.max_include_depth) +
               ")")
        ->type_name("N");
    sub->add_option_function<std::string>(
           "--compile-timeout",
           [&limits](const std::string& t) {
               limits.compile_seconds = parse_seconds("--compile-timeout", t);
           },
           "seconds one user program may take to compile and link (default " +
               format_number(d.compile_seconds) + ")")
        ->type_name("SECONDS");
    sub->add_option_function<std::string>(
           "--eval-timeout",
           [&limits](const std::string& t) {
               limits.eval_seconds = parse_seconds("--eval-timeout", t);
           },
           "seconds one draw or evaluation of a user's shader may take: llvmpipe has no GPU "
           "watchdog (default " +
               format_number(d.eval_seconds) + ")")
        ->type_name("SECONDS");
    sub->add_option_function<std::string>(
           "--memory-limit",
           [&limits](const std::string& t) {
               limits.memory_bytes = parse_byte_size("--memory-limit", t, 64 * kMiB, kTiB);
           },
           "address space of the process that compiles and runs a user's shader (default " +
               byte_size_text(d.memory_bytes) + ")")
        ->type_name("SIZE");
}

void add_timeout_option(CLI::App* sub, double& seconds)
{
    sub->add_option_function<std::string>(
           "--timeout",
           [&seconds](const std::string& t) { seconds = parse_seconds("--timeout", t); },
           "seconds for the whole run with a user's shader, in a child process (default " +
               format_number(kDefaultTimeoutSeconds) + ")")
        ->type_name("SECONDS");
}

} // namespace onlab
