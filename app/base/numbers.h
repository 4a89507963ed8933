// The one pi of every layer (C++17 has no <numbers>).
#pragma once

namespace onlab {

// To double precision; T(kPi) rounds it once to float, as GLSL's float literal does.
constexpr double kPi = 3.14159265358979323846;

} // namespace onlab
