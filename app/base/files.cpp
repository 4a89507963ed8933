// Output files: staged to exclusive temporaries, every write checked, renamed together.
#include "base/files.h"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <system_error>

#include "base/errors.h"
#include "base/fd.h"
#include "base/parse.h"

namespace fs = std::filesystem;

namespace onlab {

namespace {

fs::path directory_of(const fs::path& path)
{
    return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

std::string reason(int error) { return std::generic_category().message(error); }

UsageError cannot_write(const fs::path& path, const std::string& why)
{
    return UsageError("cannot write '" + printable(path.string()) + "': " + why);
}

// Why the thing at `path` may not be replaced, or "" when nothing or a regular file is there.
// lstat: a link is judged as a link, never by what it points at.
std::string what_blocks(const fs::path& path)
{
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0)
        return ""; // nothing there; any other reason, the open or the rename will give
    switch (st.st_mode & S_IFMT) {
    case S_IFREG: return "";
    case S_IFDIR: return "it is a directory";
    case S_IFLNK: return "it is a symbolic link, not a regular file";
    case S_IFCHR: return "it is a character device, not a regular file";
    case S_IFBLK: return "it is a block device, not a regular file";
    case S_IFIFO: return "it is a FIFO, not a regular file";
    case S_IFSOCK: return "it is a socket, not a regular file";
    default: return "it is not a regular file";
    }
}

// `count` letters from the kernel's random source: 5 bits each, so none is likelier than another.
std::string random_letters(size_t count)
{
    unsigned char bytes[32];
    size_t got = 0;
    while (got < count) {
        const ssize_t n = ::getrandom(bytes + got, count - got, 0);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            throw EnvironmentError("no random bytes for a temporary file's name: " + reason(errno));
        got += size_t(n);
    }
    static const char kLetters[] = "abcdefghijklmnopqrstuvwxyz234567";
    std::string text;
    for (size_t k = 0; k < count; ++k)
        text += kLetters[bytes[k] % 32];
    return text;
}

} // namespace

bool is_standard_output(const fs::path& path) { return path == "-"; }

void check_output_path(const fs::path& path)
{
    if (is_standard_output(path))
        return;
    const fs::path dir = directory_of(path);
    if (!fs::is_directory(dir))
        throw cannot_write(path, "directory '" + printable(dir.string()) + "' does not exist");
    // What is at the name first: "a character device" tells more about /dev/null than that /dev
    // is not writable.
    if (const std::string why = what_blocks(path); !why.empty())
        throw cannot_write(path, why);
    if (::access(dir.c_str(), W_OK) != 0)
        throw cannot_write(path, "directory '" + printable(dir.string()) + "' is not writable");
}

void check_not_standard_output(const fs::path& path)
{
    if (is_standard_output(path))
        throw UsageError("'-': an image is written to a file, not to standard output");
}

int create_temporary(const fs::path& path, fs::path& name, const std::function<std::string()>& draw)
{
    // The target's name, hidden, says whose temporary one is (a killed run can leave one); cut so
    // that the whole stays within NAME_MAX (255 bytes).
    const std::string leaf = path.filename().string().substr(0, 200);
    // 60 random bits: a name that cannot be guessed ahead, so drawing again is almost never needed.
    for (int attempt = 0; attempt < 16; ++attempt) {
        name =
            directory_of(path) / ("." + leaf + "." + (draw ? draw() : random_letters(12)) + ".tmp");
        const int fd =
            ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0)
            return fd;
        if (errno != EEXIST)
            throw cannot_write(path, reason(errno));
    }
    throw cannot_write(path, "every temporary name drawn beside it was taken");
}

void write_checked(int fd, std::string_view bytes, const fs::path& path)
{
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw cannot_write(path, reason(errno));
        if (n == 0) // not for a regular file; a loop that could never end is refused all the same
            throw cannot_write(path, "the system wrote nothing");
        bytes.remove_prefix(size_t(n));
    }
}

void write_standard_output(std::string_view text)
{
    errno = 0;
    const bool written = std::fwrite(text.data(), 1, text.size(), stdout) == text.size();
    const int write_error = errno;
    if (std::fflush(stdout) != 0 || !written)
        throw UsageError("cannot write standard output: " +
                         reason(!written && write_error != 0 ? write_error : errno));
}

Outputs::~Outputs()
{
    for (const Staged& f : files_)
        ::unlink(f.temporary.c_str());
}

void Outputs::stage(const fs::path& path, std::string_view bytes)
{
    if (is_standard_output(path)) {
        if (standard_output_)
            throw UsageError("'-': standard output takes one output of a run");
        standard_output_.emplace(bytes);
        return;
    }
    for (const Staged& f : files_)
        if (fs::absolute(f.path).lexically_normal() == fs::absolute(path).lexically_normal())
            throw cannot_write(path, "two outputs of the run have that name");
    check_output_path(path); // again: the name may have been taken since the command began
    fs::path temporary;
    UniqueFd fd(create_temporary(path, temporary));
    files_.push_back({path, temporary}); // from here on, removed unless committed
    write_checked(fd.fd, bytes, path);
    // On disk before the rename: else a crash after it could leave the name on an empty file.
    if (::fsync(fd.fd) != 0)
        throw cannot_write(path, reason(errno));
    if (::close(fd.release()) != 0) // an NFS write error may be told only here
        throw cannot_write(path, reason(errno));
}

void Outputs::commit()
{
    // Every name once more before any is replaced: one taken since stage() by a link, a device or
    // a directory fails the run whole.
    for (const Staged& f : files_)
        if (const std::string why = what_blocks(f.path); !why.empty())
            throw cannot_write(f.path, why);
    if (standard_output_)
        write_standard_output(*standard_output_);
    // Only renames are left, and what can still go wrong is narrow: a rename that fails (the
    // disk gone, the name made a directory since the check above) leaves the outputs renamed
    // before it in place; a link or device put under a name between that check and its rename
    // is replaced by the rename (rename never writes through a link); and a power cut can undo
    // renames that were not yet on disk (the directory is not synced).
    while (!files_.empty()) {
        std::error_code ec;
        fs::rename(files_.front().temporary, files_.front().path, ec);
        if (ec)
            throw cannot_write(files_.front().path, ec.message());
        files_.erase(files_.begin());
    }
}

void write_text_file(const fs::path& path, const std::string& text)
{
    Outputs outputs;
    outputs.stage(path, text);
    outputs.commit();
}

bool is_inside(const fs::path& inner, const fs::path& folder)
{
    auto i = inner.begin();
    for (auto f = folder.begin(); f != folder.end(); ++f, ++i)
        if (i == inner.end() || *i != *f)
            return false;
    return true;
}

std::string hidden_part(const fs::path& relative)
{
    for (const fs::path& part : relative)
        if (part.native().size() > 1 && part.native()[0] == '.' && part != "..")
            return part.string();
    return "";
}

fs::path installed_or_source(const std::string& relative, const fs::path& source)
{
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && fs::exists(exe.parent_path() / "../share/onlab" / relative)) // cmake --install
        return (exe.parent_path() / "../share/onlab" / relative).lexically_normal();
    return source;
}

} // namespace onlab
