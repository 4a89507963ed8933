// What both fuzz targets hold every answer to.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace onlab::test {

[[noreturn]] inline void bug(const char* target, const std::string& what)
{
    std::fprintf(stderr, "%s: %s\n", target, what.c_str());
    std::abort();
}

// A documented UsageError is one printable line: no newline to split it, no control character
// (an escape, a carriage return) echoed from the input to garble the terminal.
inline void check_message(const char* target, const std::string& message)
{
    for (const char c : message) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f)
            bug(target, "the error message holds control character " + std::to_string(u) + ": " +
                            message.substr(0, 200));
    }
}

} // namespace onlab::test
