// Helpers of the e2e tests of user models (test_user_shaders.cpp, test_user_render.cpp): a file
// under tests/data/user, and the shape every refusal of bad user input has.
#pragma once

#include <doctest/doctest.h>

#include <string>

#include "support.h"

namespace onlab::test {

// A file under tests/data/user, as an absolute path.
inline std::string user_data_file(const std::string& name)
{
    return (source_dir() / "tests/data/user" / name).string();
}

// Exit code 2, one line on stderr starting "onlab: " and containing `what`, nothing on stdout.
inline void check_refusal(const RunResult& r, const std::string& what)
{
    CAPTURE(r.err);
    CHECK(r.exit_code == 2);
    CHECK(lines_of(r.err).size() == 1);
    CHECK(r.err.rfind("onlab: ", 0) == 0);
    CHECK(r.err.find(what) != std::string::npos);
    CHECK(r.out.empty());
}

} // namespace onlab::test
