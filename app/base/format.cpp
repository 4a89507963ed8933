// printf into a std::string, sized by a first pass that writes nothing.
#include "base/format.h"

#include <cstdarg>
#include <cstdio>

namespace onlab {

std::string format_text(const char* format, ...)
{
    va_list args;
    va_start(args, format);
    va_list again;
    va_copy(again, args);
    const int n = std::vsnprintf(nullptr, 0, format, args);
    va_end(args);
    std::string text(n > 0 ? size_t(n) : 0, '\0');
    if (n > 0) // C++17's data() is writable; vsnprintf's NUL goes into the string's own
        std::vsnprintf(text.data(), text.size() + 1, format, again);
    va_end(again);
    return text;
}

std::string format_number(double x) { return format_text("%g", x); }

} // namespace onlab
