// Hot reload of the shaders: a file watch by modification times, and the rebuild it triggers.
#include "ui/hot_reload.h"

#include <algorithm>
#include <cstdio>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <system_error>
#include <utility>

#include "base/errors.h"
#include "render/renderer.h"

namespace fs = std::filesystem;

namespace onlab::ui {

FileWatch::FileWatch(fs::path root) : root_(std::move(root)) { changed(); }

bool FileWatch::changed(const std::vector<fs::path>& files)
{
    std::map<std::string, fs::file_time_type> now;
    // A file an editor is replacing may vanish between listing and stat: it is skipped this time
    // and seen on the next look.
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(root_, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file(ec))
            now[it->path().string()] = it->last_write_time(ec);
    bool differ = now != times_;
    times_ = std::move(now);
    std::map<std::string, fs::file_time_type> file_now;
    for (const fs::path& f : files) {
        std::error_code file_ec;
        const fs::file_time_type t = fs::last_write_time(f, file_ec);
        if (!file_ec)
            file_now[f.string()] = t;
    }
    for (const fs::path& f : files_) { // only the files watched before: a new one is no change
        if (std::find(files.begin(), files.end(), f) == files.end())
            continue;
        const auto before = file_times_.find(f.string()), after = file_now.find(f.string());
        differ |= (before == file_times_.end()) != (after == file_now.end()) ||
                  (before != file_times_.end() && before->second != after->second);
    }
    file_times_ = std::move(file_now);
    files_ = files;
    return differ;
}

HotReload::HotReload(const fs::path& glsl_root)
    : root_(glsl_root), watch_(glsl_root), last_check_(std::chrono::steady_clock::now())
{
}

std::string HotReload::watched(const Renderer& renderer) const
{
    std::string text = root_.string();
    for (const fs::path& f : renderer.user_files())
        text += ", " + f.string();
    return text;
}

ReloadResult HotReload::poll(Renderer& renderer, std::chrono::steady_clock::time_point now)
{
    ReloadResult r;
    if (now - last_check_ <= std::chrono::milliseconds(250))
        return r;
    last_check_ = now;
    if (!watch_.changed(renderer.user_files()))
        return r;
    r.reloaded = true;
    try {
        renderer.reload_programs();
        std::fprintf(stderr, "onlab window: shaders reloaded\n");
#if defined(__GLIBC__)
        // Compiling a program allocates and frees megabytes (LLVM's); glibc keeps freed heap
        // unless trimmed, so that a long session's reloads would show as growth of the RSS.
        malloc_trim(0);
#endif
    } catch (const UsageError& e) {
        r.error = e.what();
        std::fprintf(stderr, "onlab window: %s\n", e.what());
    }
    return r;
}

} // namespace onlab::ui
