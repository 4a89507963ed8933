// Hot reload of the shaders: a file watch by modification times, and the rebuild it triggers.
#include "ui/hot_reload.h"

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

bool FileWatch::changed()
{
    std::map<std::string, fs::file_time_type> now;
    // A file an editor is replacing may vanish between listing and stat: it is skipped this time
    // and seen on the next look.
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(root_, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file(ec))
            now[it->path().string()] = it->last_write_time(ec);
    const bool differ = now != times_;
    times_ = std::move(now);
    return differ;
}

HotReload::HotReload(const fs::path& glsl_root)
    : watch_(glsl_root), last_check_(std::chrono::steady_clock::now())
{
}

ReloadResult HotReload::poll(Renderer& renderer, std::chrono::steady_clock::time_point now)
{
    ReloadResult r;
    if (now - last_check_ <= std::chrono::milliseconds(250))
        return r;
    last_check_ = now;
    if (!watch_.changed())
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
