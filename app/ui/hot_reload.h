// Hot reload: the glsl directory watched while the window runs, its programs rebuilt on a change.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <string>

namespace onlab {
class Renderer;
}

namespace onlab::ui {

// Modification times of every file under a directory, to tell that one changed.
class FileWatch {
  public:
    explicit FileWatch(std::filesystem::path root);
    // Whether any file was added, removed or rewritten since the last call (or construction).
    bool changed();

  private:
    std::filesystem::path root_;
    std::map<std::string, std::filesystem::file_time_type> times_;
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
    // At most every 250 ms: if a file changed, the renderer's programs are rebuilt; each outcome
    // is printed as one line on stderr.
    ReloadResult poll(Renderer& renderer, std::chrono::steady_clock::time_point now);

  private:
    FileWatch watch_;
    std::chrono::steady_clock::time_point last_check_;
};

} // namespace onlab::ui
