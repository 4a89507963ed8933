// Numbers into text, the one way onlab writes them: printf's conversions, into a std::string.
#pragma once

#include <string>

namespace onlab {

// printf's text for `format` and the arguments, whole whatever its length; the compiler checks
// the arguments against a literal format.
std::string format_text(const char* format, ...) __attribute__((format(printf, 1, 2)));

// A number as a message writes it: "%g" (0.5, 20, 1e-06).
std::string format_number(double x);

} // namespace onlab
