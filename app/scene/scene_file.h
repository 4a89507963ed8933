// Scene files (JSON): the camera, one directional light, and objects (one grid and any number of
// free spheres), each with its material. See scenes/README.md for the format.
#pragma once

#include <filesystem>
#include <istream>

#include "scene/scene.h"

namespace onlab {

// Throws UsageError "FILE: PATH: what (value)" for bad JSON, an unknown key, a wrong type, an
// unknown model or a value out of range; nothing is drawn or written then.
GridScene load_scene(const std::filesystem::path& file);
// The same from a stream (the fuzz target's way in); `file` only names it in errors and reports.
GridScene parse_scene(std::istream& in, const std::filesystem::path& file);

// The scenes directory beside the running executable (where the build copies it).
std::filesystem::path default_scenes_dir();

} // namespace onlab
