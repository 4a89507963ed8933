// A user's shader file (file:PATH): read with its includes confined to its folder and every size
// bounded, checked (user_brdf's signature, the reserved onlab_ prefix, annotated parameters)
// before a driver sees it, and compiled after onlab's own text by ShaderLibrary::load.
#pragma once

#include <string>
#include <vector>

#include "brdf/models.h"
#include "gl/shader_source.h"

namespace onlab {

namespace gl {
class Program;
}

struct UserLimits {                    // every bound on a user shader, with its default
    size_t max_source_bytes = 1 << 20; // the user's source, includes counted
    int max_include_depth = 16;
    double compile_seconds = 60; // compile + link of one user program
    double eval_seconds = 20;    // one draw or evaluation batch (llvmpipe has no watchdog)
    size_t memory_bytes = size_t(4) << 30; // RLIMIT_AS of check's child process
};

// `uniform float NAME; // @param(MIN, MAX, DEFAULT)`: value is the default until --param sets it.
struct UserParam {
    std::string name;
    double min, max, value;
    int line;         // in `file`
    std::string file; // the display name of the file that declares it
};

// What a program compiles (gl/shader_source.h's UserBrdf: the path as given, the source
// expanded with translate_log naming PATH:LINE in the user's file, user_brdf's declaration, the
// #extension lines, the compile bound of the limits it was loaded with), and its parameters.
struct UserShader : UserBrdf {
    std::vector<UserParam> params;
};

// The signature every user file defines (quoted in messages and docs).
constexpr const char* kUserBrdfSignature =
    "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)";

// Throws UsageError, one line naming PATH or PATH:LINE (an include as written), for: a file that
// cannot be read or is not a regular file; an include that is absolute, climbs out of the folder
// of `path` (.., or a symbolic link resolved), names onlab's library, or is nested too deep; a
// source over limits.max_source_bytes (never read past it); a hidden file or folder (as written
// or as resolved); a hard link, or a file swapped between its check and its opening; #version
// other than `#version 330` on line 1 of `path`; #line; `##` or a line ending in `\`; a file
// ending inside a block comment or an #if; an identifier starting with onlab_ or ONLAB_; no
// user_brdf or one with another signature; a uniform without its @param annotation or with MIN <=
// DEFAULT <= MAX broken. Never quotes more than one line of the user's source, cut and made
// printable.
UserShader load_user_shader(const std::string& path, const UserLimits& limits = {});

// Throws UsageError for a name no shader declares, or a value outside a declaring shader's range.
void check_user_params(const std::vector<UserShader>& shaders, const UserParams& values);

// "NAME=VALUE" (--param), added to `values` (a later one of a name overrides); throws UsageError
// for a malformed one or a value that is not a finite number.
void parse_user_param(const std::string& text, UserParams& values);

// The shader's parameters as uniforms of `program` (in use): the value given, else the default.
void set_user_uniforms(const gl::Program& program, const UserShader& shader,
                       const UserParams& values);

// The parameters with the values a program gets, "k=0.5 (default), s=2": for --report.
std::string describe_user_params(const UserShader& shader, const UserParams& values);

} // namespace onlab
