// Scene files (JSON): the camera, one directional light, and objects (one grid and any number of
// free spheres), each with its material. See scenes/README.md for the format.
#pragma once

#include <filesystem>
#include <istream>
#include <vector>

#include "scene/scene.h"

namespace onlab {

// Throws UsageError "FILE: PATH: what (value)" for bad JSON, an unknown key, a wrong type, an
// unknown model or a value out of range; nothing is drawn or written then. A file that cannot be
// read gets "cannot read scene 'FILE': " and why: no such file, a directory, or the system's
// reason (permission denied). `file` is looked up as find_scene says.
// A model `file:PATH` is read from the scene file's folder (PATH relative to it), and only from
// there or from a folder of `model_dirs` (--allow-models): with symbolic links resolved, the file
// must lie inside one of them, and no part of its path below it may be hidden (.git). Else one
// refusal, the same for a file that does not exist and one that lies elsewhere.
GridScene load_scene(const std::filesystem::path& file,
                     const std::vector<std::filesystem::path>& model_dirs = {});

// Where a scene named on the command line is read from: `given` itself if it exists or names a
// directory (a/b.json, ./b.json); a bare file name (moon.json) that does not exist in the working
// directory is looked up in default_scenes_dir(), so that an installed onlab finds the scenes it
// installed. The working directory comes first: a user's own moon.json is never shadowed.
std::filesystem::path find_scene(const std::filesystem::path& given);
// The same from a stream (the fuzz target's way in); `file` only names it in errors and reports.
GridScene parse_scene(std::istream& in, const std::filesystem::path& file,
                      const std::vector<std::filesystem::path>& model_dirs = {});

// The scenes directory: an installed onlab's share/onlab/scenes, else the source tree's (the build
// copies nothing; base/files.h's installed_or_source).
std::filesystem::path default_scenes_dir();

} // namespace onlab
