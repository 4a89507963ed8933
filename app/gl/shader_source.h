// GLSL loaded at run time from a directory: #include expanded with #line mapping, variant
// #defines inserted after #version, and driver messages translated back to glsl/<file>:<line>.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace onlab {

struct ExpandedSource {
    std::string text;               // what the driver compiles
    std::vector<std::string> files; // #line source-string id -> path relative to the glsl root
    std::vector<std::vector<std::string>> lines; // id -> that file's lines, to quote a failure

    // "0:12(5): error: x" -> "glsl/brdf/oren_nayar.glsl:12: error: x" and the line quoted.
    std::string translate_log(const std::string& driver_log) const;
};

class ShaderLibrary {
  public:
    // Throws UsageError if root is not a directory.
    explicit ShaderLibrary(std::filesystem::path root);

    // Throws UsageError naming the file and line of a missing include or a cycle.
    ExpandedSource load(const std::string& relative_path,
                        const std::vector<std::string>& defines = {}) const;

    const std::filesystem::path& root() const { return root_; }

  private:
    std::filesystem::path root_;
};

// The glsl directory beside the running executable (where the build copies it).
std::filesystem::path default_glsl_dir();

} // namespace onlab
