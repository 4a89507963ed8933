// Helpers of the command line's unit tests: argv from words, and the message of a UsageError.
#pragma once

#include <doctest/doctest.h>

#include <iostream>
#include <string>
#include <vector>

#include "base/errors.h"
#include "cli/command_line.h"
#include "usage_error.h"

namespace onlab::test {

// parse_command_line over "onlab" followed by `words`.
inline CommandLine parse_words(std::vector<std::string> words, std::ostream& help = std::cout)
{
    words.insert(words.begin(), "onlab");
    std::vector<const char*> argv;
    for (const std::string& w : words)
        argv.push_back(w.c_str());
    return parse_command_line(int(argv.size()), argv.data(), help);
}

// Whether `message` begins with `prefix`: the option, then its value.
inline bool starts_with(const std::string& message, const std::string& prefix)
{
    return message.rfind(prefix, 0) == 0;
}

} // namespace onlab::test
