// Hot reload: the glsl directory and the user models' files (file:PATH, their includes) watched
// while the window runs, the programs rebuilt on a change.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace onlab {
class Renderer;
}

namespace onlab::ui {

// Modification times of every file under a directory, and of files named beside it (a user
// model's, anywhere), to tell that one changed.
class FileWatch {
  public:
    explicit FileWatch(std::filesystem::path root);
    // Whether any file under the root was added, removed or rewritten since the last call (or
    // construction), or one of `files` that the last call was given too was rewritten or removed.
    // A file first given in this call is only noted: a user model's file, loaded by the frame
    // that first draws it, is no change.
    bool changed(const std::vector<std::filesystem::path>& files = {});

  private:
    std::filesystem::path root_;
    std::map<std::string, std::filesystem::file_time_type> times_, file_times_;
    std::vector<std::filesystem::path> files_;
};

// What a look at the glsl directory did.
struct ReloadResult {
    bool reloaded = false; // a file had changed and the programs were rebuilt (or tried)
    std::string error;     // why the rebuild failed; the renderer keeps its last good programs
};

// Polls the directory four times a second (a scan per frame would cost more than a frame).
class HotReload {
  public:
    explicit HotReload(const std::filesystem::path& glsl_root);
    // At most every 250 ms: if a file changed (glsl/, or a user model's file the renderer has
    // loaded), the renderer's programs are rebuilt; each outcome is printed as one line on stderr
    // (a failure as PATH:LINE: ..., the last good programs kept).
    ReloadResult poll(Renderer& renderer, std::chrono::steady_clock::time_point now);
    // What is watched, for the window's "watching" line: the glsl directory, then the user
    // models' files that `renderer` has loaded.
    std::string watched(const Renderer& renderer) const;

  private:
    std::filesystem::path root_;
    FileWatch watch_;
    std::chrono::steady_clock::time_point last_check_;
};

} // namespace onlab::ui
