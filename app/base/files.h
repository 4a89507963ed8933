// Output files written whole or not at all, never through a link and never over anything but a
// regular file: each staged to a new temporary beside it, then renamed into place with the run's
// other outputs.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace onlab {

// "-", the name of standard output for a text report (JSON, Markdown, CSV).
bool is_standard_output(const std::filesystem::path& path);

// Throws UsageError naming `path` unless a file can be put there: its directory exists and is
// writable, and nothing is at the name or a regular file is. A directory, a device, a FIFO, a
// socket or a symbolic link (dangling or not) is refused: the rename would replace it, and a link
// planted under a report's name is not the report's to replace. "-" passes (standard output).
// Called by the commands before their long work, and again for each file as it is staged.
void check_output_path(const std::filesystem::path& path);

// Throws UsageError for "-": an image is bytes for a file, not for a terminal or a pipe.
void check_not_standard_output(const std::filesystem::path& path);

// Creates a new file for writing beside `path` (in its directory, so that rename is atomic), with
// an unpredictable name, O_CREAT | O_EXCL | O_NOFOLLOW: a link or file already under that name
// is never opened, the name is drawn again. Mode 0666 less the umask, as a file made by fopen.
// Returns the descriptor and sets `name`; throws UsageError naming `path` on failure. `draw`, if
// given, draws the name's random part in place of the kernel's random source (for tests).
int create_temporary(const std::filesystem::path& path, std::filesystem::path& name,
                     const std::function<std::string()>& draw = {});

// Writes all of `bytes` to `fd`, retrying on EINTR; throws UsageError naming `path` with the
// system's reason ("No space left on device") when a write fails.
void write_checked(int fd, std::string_view bytes, const std::filesystem::path& path);

// Writes `text` to standard output and flushes it; throws UsageError with the system's reason
// when either fails (a closed pipe, a full disk behind a redirection).
void write_standard_output(std::string_view text);

// The outputs of one run, all or none. stage() writes a file's bytes to a new temporary beside it
// (each write, the fsync and the close checked) or holds what goes to standard output; commit()
// writes standard output, then renames every temporary onto its name. Destroyed before commit()
// (an error thrown on the way), it removes its temporaries: a run that fails part way leaves
// none of its files, and every file of the same name as it was.
class Outputs {
  public:
    Outputs() = default;
    ~Outputs();
    Outputs(const Outputs&) = delete;
    Outputs& operator=(const Outputs&) = delete;

    // "-": standard output, which only one output of a run can take.
    void stage(const std::filesystem::path& path, std::string_view bytes);
    // Whether an output staged so far is "-" (a command then prints nothing else there).
    bool has_standard_output() const { return standard_output_.has_value(); }
    void commit();

  private:
    struct Staged {
        std::filesystem::path path, temporary;
    };
    std::vector<Staged> files_;
    std::optional<std::string> standard_output_;
};

// Writes `text` to `path` ("-": standard output) as a run of one output.
void write_text_file(const std::filesystem::path& path, const std::string& text);

// `relative` in ../share/onlab/ from the running executable if it exists there (where cmake
// --install puts glsl/, scenes/ and data/), else `source`, its place in the source tree: a binary
// in a build tree reads the repository's own files, so an edited shader is what runs (and what
// the window's hot reload watches), never a copy made at build time.
std::filesystem::path installed_or_source(const std::string& relative,
                                          const std::filesystem::path& source);

// Whether `inner` is `folder` or below it (both canonical): the confinement of a user's shader
// includes (user/user_shader.cpp) and of a scene's file: models (scene/scene_file.cpp).
bool is_inside(const std::filesystem::path& inner, const std::filesystem::path& folder);

// The first part of `relative` that is hidden (".git", ".env"; ".." is none), or "": a file there
// is never a shader (a folder may be a repository's root, whose .git/config can hold a token).
std::string hidden_part(const std::filesystem::path& relative);

} // namespace onlab
