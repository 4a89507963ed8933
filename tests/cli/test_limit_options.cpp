// cli/limit_options.h: each bound on a user's shader has an option, a default stated in --help,
// and a one-line refusal naming the option and the value.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/limit_options.h"
#include "usage_error.h"

using onlab::test::usage_error;

using namespace onlab;

namespace {

struct Parsed {
    UserLimits limits;
    double timeout = kDefaultTimeoutSeconds;
};

Parsed parse(std::vector<std::string> words)
{
    Parsed p;
    CLI::App app("test");
    add_limit_options(&app, p.limits);
    add_timeout_option(&app, p.timeout);
    words.insert(words.begin(), "test");
    std::vector<const char*> argv;
    for (const std::string& w : words)
        argv.push_back(w.c_str());
    app.parse(int(argv.size()), argv.data());
    return p;
}

} // namespace

TEST_SUITE("limit options")
{
    TEST_CASE("no option leaves every bound at UserLimits' default")
    {
        const Parsed p = parse({});
        const UserLimits d;
        CHECK(p.limits.max_source_bytes == d.max_source_bytes);
        CHECK(p.limits.max_include_depth == d.max_include_depth);
        CHECK(p.limits.compile_seconds == d.compile_seconds);
        CHECK(p.limits.eval_seconds == d.eval_seconds);
        CHECK(p.limits.memory_bytes == d.memory_bytes);
        CHECK(p.timeout == kDefaultTimeoutSeconds);
    }

    TEST_CASE("each option sets its bound, sizes in bytes or binary units")
    {
        const Parsed p =
            parse({"--max-source-size", "64K", "--max-include-depth", "3", "--compile-timeout",
                   "2.5", "--eval-timeout", "0.5", "--memory-limit", "1.5GiB", "--timeout", "30"});
        CHECK(p.limits.max_source_bytes == 64 * 1024);
        CHECK(p.limits.max_include_depth == 3);
        CHECK(p.limits.compile_seconds == 2.5);
        CHECK(p.limits.eval_seconds == 0.5);
        CHECK(p.limits.memory_bytes == (size_t(3) << 29));
        CHECK(p.timeout == 30);
        CHECK(parse({"--max-source-size", "2000"}).limits.max_source_bytes == 2000);
        CHECK(parse({"--memory-limit", "512M"}).limits.memory_bytes == (size_t(512) << 20));
        CHECK(parse({"--memory-limit", "1gb"}).limits.memory_bytes == (size_t(1) << 30));
    }

    TEST_CASE("a bad bound is one line naming the option and the value")
    {
        CHECK(usage_error([] {
                  parse({"--memory-limit", "lots"});
              }) == "--memory-limit 'lots': expected a size from 64 MiB to 1 TiB, in bytes or with "
                    "K, M, G or T (binary: 4G)");
        CHECK(usage_error([] {
                  parse({"--memory-limit", "1M"});
              }).rfind("--memory-limit '1M':", 0) == 0);
        CHECK(usage_error([] {
                  parse({"--max-source-size", "2G"});
              }).rfind("--max-source-size '2G':", 0) == 0);
        CHECK(usage_error([] {
                  parse({"--eval-timeout", "0"});
              }) == "--eval-timeout '0': expected seconds above 0, at most 1e6");
        CHECK(usage_error([] {
                  parse({"--compile-timeout", "inf"});
              }).rfind("--compile-timeout 'inf':", 0) == 0);
        CHECK(usage_error([] { parse({"--timeout", "-3"}); }).rfind("--timeout '-3':", 0) == 0);
        CHECK(usage_error([] {
                  parse({"--max-include-depth", "1e9"});
              }) == "--max-include-depth '1e9': expected a whole number from 0 to 256");
    }

    TEST_CASE("a byte count is written in the largest binary unit that divides it, else in B")
    {
        CHECK(byte_size_text(0) == "0 B");
        CHECK(byte_size_text(1) == "1 B");
        CHECK(byte_size_text(1000) == "1000 B"); // decimal thousands are not KiB
        CHECK(byte_size_text(1025) == "1025 B");
        CHECK(byte_size_text(1024) == "1 KiB");
        CHECK(byte_size_text(1536) == "1536 B");              // 1.5 KiB
        CHECK(byte_size_text(size_t(3) << 19) == "1536 KiB"); // 1.5 MiB: whole KiB, not MiB
        CHECK(byte_size_text(size_t(64) << 20) == "64 MiB");
        CHECK(byte_size_text(size_t(4) << 30) == "4 GiB");
        CHECK(byte_size_text(size_t(1) << 40) == "1 TiB");
    }

    TEST_CASE("--help states every default")
    {
        UserLimits limits;
        double timeout = kDefaultTimeoutSeconds;
        CLI::App app("test");
        add_limit_options(&app, limits);
        add_timeout_option(&app, timeout);
        const std::string help = app.help();
        for (const char* d : {"(default 1 MiB)", "(default 16)", "(default 60)", "(default 20)",
                              "(default 4 GiB)", "(default 600)"})
            CHECK_MESSAGE(help.find(d) != std::string::npos, d);
    }
}
