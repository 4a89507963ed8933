// The checks a user's expanded shader passes before a driver sees it: the reserved prefix,
// user_brdf's signature and the annotated parameters (user/user_shader.h says which and why).
#pragma once

#include <string>
#include <vector>

#include "user/user_shader.h"

namespace onlab {

// Each line with its comments blanked out (block comments across lines too), so that checks see
// code only; a quoted include name is kept as it is. `open_line`, if given: the 0-based line of a
// block comment still open at the end, npos if none.
std::vector<std::string> strip_comments(const std::vector<std::string>& lines,
                                        size_t* open_line = nullptr);

// The longest line a std::regex sees: libstdc++'s matcher recurses per character, so a long line
// of a user's (a megabyte of #define) would overflow the stack.
constexpr size_t kMaxRegexLine = 1024;

// `code`: a #version line, comments stripped. Throws unless it is `#version 330 [core]` and on
// the first line of the file given.
void check_version(const std::string& code, const std::string& where, bool first_line);

// The prefix, user_brdf and parameter checks over every file of the shader; fills its params.
void check_user_source(UserShader& shader);

} // namespace onlab
