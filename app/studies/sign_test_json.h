// How every study's JSON writes a sign test (studies/timing.h), so that scripts/ reads one shape.
#pragma once

#include <nlohmann/json.hpp>

#include "studies/timing.h"

namespace onlab {

// {"slower", "frames", "p", "verdict"}: the verdict at SignTest::kLevel, "slower", "faster" or
// "same".
inline nlohmann::ordered_json sign_test_json(const SignTest& t)
{
    return {{"slower", t.slower}, {"frames", t.frames}, {"p", t.p}, {"verdict", t.verdict()}};
}

} // namespace onlab
