// GLSL loaded at run time from a directory: #include expanded with #line mapping, variant
// #defines inserted after #version, and driver messages translated back to glsl/<file>:<line>
// (or to PATH:LINE in a user's BRDF, compiled after onlab's own text: "onlab:brdf").
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace onlab {

// Each file's lines are numbered from id * kLineStride in #line directives, and the id is also
// given as the source-string number. Mesa 22 keeps the source number in syntax errors but drops
// it (reports 0) in semantic ones, while the line survives both; so the line alone identifies the
// file. Files are limited to kLineStride - 1 lines.
constexpr size_t kLineStride = 100000;
// "#line <id * kLineStride + line> <id>\n".
std::string line_directive(size_t line, size_t id);

struct ExpandedSource {
    std::string text; // what the driver compiles
    // #line source-string id -> onlab's files: the path relative to the glsl root; the user's
    // (from_user[id]): the name messages give it, PATH or a path beside PATH.
    std::vector<std::string> files;
    std::vector<std::vector<std::string>> lines; // id -> that file's lines, to quote a failure
    std::vector<bool> from_user;                 // id -> whether the file is the user's

    bool is_user_file(size_t id) const { return id < from_user.size() && from_user[id]; }
    bool has_user_file() const;
    // How messages name file `id`: glsl/<relative> for onlab's, the user's as given, made
    // printable (base/parse.h: a name is the user's input too).
    std::string display_name(size_t id) const;

    // "0:12(5): error: x" -> "glsl/brdf/oren_nayar.glsl:12: error: x" and the line quoted. With a
    // user's file in the source: the first error only, in one line, its source line (the user's
    // own, never an onlab file's in that case) cut short and made printable.
    std::string translate_log(const std::string& driver_log) const;
};

// A user's BRDF as a program compiles it, already read and checked (user/user_shader.h makes it):
// only `declaration` stands where onlab's text includes "onlab:brdf", and `source` follows the
// last line of onlab's, so that nothing the user writes comes before onlab's code.
struct UserBrdf {
    std::string path;                    // as given: compile and link errors name it
    ExpandedSource source;               // expanded, #line-mapped, every file from_user
    std::string declaration;             // the prototype of the function onlab's text calls
    std::vector<std::string> extensions; // "#extension NAME : BEHAVIOUR", put after #version
    double compile_seconds = 0;          // the bound gl::Program keeps on its compile and link
};

class ShaderLibrary {
  public:
    // Throws UsageError if root (or a given overlay) is not a directory. A file under `overlay`
    // is read in place of root's at the same relative path: how a study compiles its own
    // variant of a file of glsl/ (app/studies/lut_study/) without a switch in the product's.
    explicit ShaderLibrary(std::filesystem::path root, std::filesystem::path overlay = {});

    // Throws UsageError naming the file and line of a missing include or a cycle. The virtual
    // include "onlab:brdf" is brdf/dispatch.glsl; with `user`, ONLAB_USER_MODEL is defined,
    // "onlab:brdf" is the user's declaration, and the user's expanded file follows the last line
    // of onlab's: a user program holds no onlab BRDF code (docs/user-shaders.md), and no text of
    // the user's comes before a line of onlab's, whatever the text is.
    ExpandedSource load(const std::string& relative_path,
                        const std::vector<std::string>& defines = {},
                        const UserBrdf* user = nullptr) const;

    const std::filesystem::path& root() const { return root_; }
    // Where `relative` is read from: the overlay's file if it has one, else root's.
    std::filesystem::path path_of(const std::string& relative) const;

  private:
    std::filesystem::path root_, overlay_;
};

// The installed share/onlab/glsl beside the running executable, else the source tree's glsl/
// (a build tree's binary reads the repository's shaders; nothing copies them: base/files.h).
std::filesystem::path default_glsl_dir();

} // namespace onlab
