// Output files written whole or not at all: a temporary sibling, then rename.
#pragma once

#include <filesystem>
#include <string>

namespace onlab {

// A temporary name in the same directory as `path` (so that rename is atomic), keeping its
// extension (OpenImageIO picks a format from it).
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

// Renames `tmp` onto `path`; on failure removes `tmp` and throws UsageError naming `path`.
void commit_temporary(const std::filesystem::path& tmp, const std::filesystem::path& path);

// Throws UsageError naming `path` if its directory is missing or not writable, or it is a
// directory itself: checked before long work, not after it.
void check_output_path(const std::filesystem::path& path);

// `relative` in ../share/onlab/ from the running executable if it exists there (where cmake
// --install puts glsl/, scenes/ and data/), else `source`, its place in the source tree: a binary
// in a build tree reads the repository's own files, so an edited shader is what runs (and what
// the window's hot reload watches), never a copy made at build time.
std::filesystem::path installed_or_source(const std::string& relative,
                                          const std::filesystem::path& source);

// Writes `text` to `path` atomically; throws UsageError naming the path on failure.
void write_text_file(const std::filesystem::path& path, const std::string& text);

} // namespace onlab
