// The message of a UsageError, for unit tests of the layers that raise them (base, cli, ...).
#pragma once

#include <string>

#include <doctest/doctest.h>

#include "base/errors.h"

namespace onlab::test {

// The message of the UsageError that f() throws (what main prints after "onlab: ", exit code
// 2); fails the test case if f() throws none.
template <typename F> std::string usage_error(F&& f)
{
    try {
        f();
    } catch (const UsageError& e) {
        return e.what();
    }
    FAIL("no UsageError");
    return "";
}

} // namespace onlab::test
