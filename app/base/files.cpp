// Atomic output files.
#include "base/files.h"

#include <unistd.h>

#include <cstdio>

#include "base/errors.h"

namespace fs = std::filesystem;

namespace onlab {

fs::path temporary_sibling(const fs::path& path)
{
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    return dir / ("." + path.stem().string() + ".tmp" + std::to_string(getpid()) +
                  path.extension().string());
}

void commit_temporary(const fs::path& tmp, const fs::path& path)
{
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        // The removal's own code apart: it would overwrite the rename's reason with "Success".
        std::error_code removed;
        fs::remove(tmp, removed);
        throw UsageError("cannot write '" + path.string() + "': " + ec.message());
    }
}

void check_output_path(const fs::path& path)
{
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    if (!fs::is_directory(dir))
        throw UsageError("cannot write '" + path.string() + "': directory '" + dir.string() +
                         "' does not exist");
    if (access(dir.c_str(), W_OK) != 0)
        throw UsageError("cannot write '" + path.string() + "': directory '" + dir.string() +
                         "' is not writable");
    if (fs::is_directory(path))
        throw UsageError("cannot write '" + path.string() + "': it is a directory");
}

fs::path installed_or_source(const std::string& relative, const fs::path& source)
{
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && fs::exists(exe.parent_path() / "../share/onlab" / relative)) // cmake --install
        return (exe.parent_path() / "../share/onlab" / relative).lexically_normal();
    return source;
}

void write_text_file(const fs::path& path, const std::string& text)
{
    check_output_path(path);
    const fs::path tmp = temporary_sibling(path);
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    const bool ok = f && std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (f == nullptr || std::fclose(f) != 0 || !ok) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw UsageError("cannot write '" + path.string() + "'");
    }
    commit_temporary(tmp, path);
}

} // namespace onlab
