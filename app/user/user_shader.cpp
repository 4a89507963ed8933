// Reading a user's shader: its includes confined to its folder, every read bounded, the text
// expanded with #line mapping in the user's own names and line numbers.
#include "user/user_shader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <regex>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

#include "base/errors.h"
#include "base/fd.h"
#include "base/files.h"
#include "base/format.h"
#include "base/parse.h"
#include "gl/gl.h"
#include "user/user_shader_checks.h"

namespace fs = std::filesystem;

namespace onlab {

namespace {

std::string join(const std::vector<std::string>& names)
{
    std::string text;
    for (const std::string& n : names)
        text += (text.empty() ? "" : ", ") + n;
    return cut_text(text, 200);
}

constexpr size_t kMaxUserFiles = 1000; // ids * kLineStride must stay a GLSL int
constexpr long kProcMagic = 0x9fa0, kSysfsMagic = 0x62656572;

// At most `budget` + 1 bytes of a regular file (so that "too large" is known without reading the
// rest). Opened without blocking, so a FIFO cannot hang the open; a device, a directory or a file
// of /proc or /sys is refused before a byte is read. `who` names the file in messages. `seen`:
// the file's stat when it was resolved: the file opened must be that one (no link or rename
// swapped in between), and have no other name (a hard link's may be outside the folder).
std::string read_bounded(const fs::path& file, size_t budget, const std::string& who,
                         const struct stat& seen)
{
    const UniqueFd f(open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY | O_NOFOLLOW));
    if (f.fd < 0)
        throw UsageError(who + ": cannot open (" + std::strerror(errno) + ")");
    struct stat st {};
    struct statfs sf {};
    if (fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode))
        throw UsageError(who + ": not a regular file");
    // A folder on the way swapped for a link would fool both stats alike: where the descriptor
    // really is (/proc's name for it) must be the path resolved.
    std::error_code error;
    const fs::path opened = fs::read_symlink("/proc/self/fd/" + std::to_string(f.fd), error);
    if (st.st_dev != seen.st_dev || st.st_ino != seen.st_ino || (!error && opened != file))
        throw UsageError(who + ": changed between its check and its opening, refused");
    if (st.st_nlink > 1)
        throw UsageError(who + ": a hard link, refused (its other name may be outside the "
                               "folder)");
    if (fstatfs(f.fd, &sf) == 0 &&
        (long(sf.f_type) == kProcMagic || long(sf.f_type) == kSysfsMagic))
        throw UsageError(who + ": a file of /proc or /sys, not a shader");
    std::string text;
    char buffer[65536];
    while (text.size() <= budget) {
        const size_t want = std::min(sizeof buffer, budget + 1 - text.size());
        const ssize_t got = read(f.fd, buffer, want);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0)
            throw UsageError(who + ": cannot read (" + std::strerror(errno) + ")");
        if (got == 0)
            break;
        text.append(buffer, static_cast<size_t>(got));
    }
    return text;
}

std::vector<std::string> split_lines(const std::string& text)
{
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos)
            end = text.size();
        lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

// "include" of `  #  include "x"`, "" for a line that is no directive.
std::string directive_name(const std::string& code)
{
    size_t i = code.find_first_not_of(" \t\r");
    if (i == std::string::npos || code[i] != '#')
        return "";
    i = code.find_first_not_of(" \t", i + 1);
    size_t end = i;
    while (end < code.size() &&
           (std::isalnum(static_cast<unsigned char>(code[end])) || code[end] == '_'))
        ++end;
    return i == std::string::npos ? "" : code.substr(i, end - i);
}

// `path` with every symbolic link resolved as far as the links lead: a dangling link's target
// too, so that a link out is refused as one whether or not its target exists.
fs::path resolve_links(fs::path path, std::error_code& error)
{
    for (int hops = 0; hops < 40; ++hops) {
        const fs::path resolved = fs::weakly_canonical(path, error);
        std::error_code missing; // a path that does not exist is no link: not an error here
        if (error || !fs::is_symlink(fs::symlink_status(resolved, missing)))
            return resolved;
        const fs::path target = fs::read_symlink(resolved, error);
        if (error)
            return resolved;
        path = target.is_absolute() ? target : resolved.parent_path() / target;
    }
    error = std::make_error_code(std::errc::too_many_symbolic_link_levels);
    return path;
}

// A shader's folder may be a repository's root, whose .git/config can hold a checkout token:
// hidden files and folders are never a shader's, and their lines would be quoted. `relative`:
// a path below the folder, as written or as resolved; `refused` starts the message.
void check_not_hidden(const fs::path& relative, const std::string& refused)
{
    if (const std::string part = hidden_part(relative); !part.empty())
        throw UsageError(refused + "a hidden file or folder (" + printable(cut_text(part, 40)) +
                         ")");
}

struct UserExpander {
    const UserLimits& limits;
    fs::path root;         // the canonical folder of the file given: includes stay inside it
    fs::path shown_folder; // that folder as the user wrote it, to name included files
    UserShader& shader;
    std::vector<fs::path> canonical;  // id -> the file's resolved path, to include it once
    std::vector<fs::path> inside_dir; // id -> its folder relative to root
    size_t bytes = 0;

    std::string where(size_t id, size_t line) const
    {
        return shader.source.display_name(id) + ":" + std::to_string(line + 1);
    }

    // Reads a file into a new id, counting its bytes against the bound. `who` names it in a
    // refusal: PATH, or the include as written with its file:line.
    size_t add_file(const fs::path& real, const fs::path& inside, const std::string& shown,
                    const std::string& who)
    {
        struct stat seen {}; // where `real` led when it was resolved, just now
        if (stat(real.c_str(), &seen) != 0)
            throw UsageError(who + ": cannot open (" + std::strerror(errno) + ")");
        if (shader.source.files.size() >= kMaxUserFiles)
            throw UsageError(who + ": more than " + std::to_string(kMaxUserFiles) +
                             " files included");
        const size_t left = limits.max_source_bytes - bytes;
        const std::string text = read_bounded(real, left, who, seen);
        if (text.size() > left)
            throw UsageError(who + ": the shader source is over " +
                             std::to_string(limits.max_source_bytes) +
                             " bytes, includes counted (the source-size limit)");
        // The driver takes the source as a C string and would stop at a NUL: the error then
        // names the wrong line ("unexpected end of file"), so it is refused where it is.
        if (const size_t nul = text.find('\0'); nul != std::string::npos)
            throw UsageError(
                printable(shown) + ":" +
                std::to_string(1 + std::count(text.begin(), text.begin() + nul, '\n')) +
                ": a NUL byte, not GLSL text");
        bytes += text.size();
        shader.source.files.push_back(shown);
        shader.source.lines.push_back(split_lines(text));
        shader.source.from_user.push_back(true);
        canonical.push_back(real);
        inside_dir.push_back(inside.parent_path());
        if (shader.source.lines.back().size() >= kLineStride)
            throw UsageError(who + ": longer than " + std::to_string(kLineStride - 1) + " lines");
        return shader.source.files.size() - 1;
    }

    // The include `target` of file `id` at `line` resolved inside the folder, or a refusal that
    // names the include as written and never the target's contents.
    size_t resolve(size_t id, size_t line, const std::string& target, int depth)
    {
        const std::string include =
            where(id, line) + ": #include \"" + printable(cut_text(target, 120)) + "\"";
        const std::string refused = include + " refused: ";
        if (target.rfind("onlab:", 0) == 0)
            throw UsageError(refused + "onlab's GLSL is not available to a user shader");
        if (target.empty() || fs::path(target).is_absolute())
            throw UsageError(refused + "an absolute path (includes are relative to the file)");
        if (depth + 1 > limits.max_include_depth)
            throw UsageError(refused + "nested deeper than " +
                             std::to_string(limits.max_include_depth) +
                             " (the include-depth limit)");
        const fs::path inside = (inside_dir[id] / target).lexically_normal();
        if (inside.empty() || *inside.begin() == "..")
            throw UsageError(refused + "it climbs out of the shader's folder");
        check_not_hidden(inside, refused);
        std::error_code error;
        const fs::path real = resolve_links(root / inside, error);
        // Outside first: whether a file out there exists is none of the message's business.
        if (!error && !is_inside(real, root))
            throw UsageError(refused + "it resolves outside the shader's folder (a symbolic link)");
        // A link inside the folder (cfg.glsl -> .git/config) is judged by where it leads.
        if (!error)
            check_not_hidden(real.lexically_relative(root), refused);
        if (error || !fs::exists(real))
            throw UsageError(refused + "no such file");
        for (size_t k = 0; k < canonical.size(); ++k)
            if (canonical[k] == real)
                return k; // included once per program, like onlab's own
        const std::string shown = (shown_folder / inside).generic_string();
        return add_file(real, inside, shown, include);
    }

    // The driver takes #extension only before any code, and the user's text now follows
    // onlab's: the directive is moved to the top (ShaderLibrary::load), in onlab's own spelling,
    // so that nothing but a name and a behaviour of the user's comes before onlab's code.
    void add_extension(const std::string& code, const std::string& at)
    {
        static const std::regex extension_re(
            R"(^\s*#\s*extension\s+([A-Za-z_][A-Za-z0-9_]*)\s*:\s*(require|enable|warn|disable)\s*$)");
        std::smatch m;
        if (code.size() > kMaxRegexLine || !std::regex_match(code, m, extension_re))
            throw UsageError(
                at + ": #extension must read '#extension NAME : " + "require|enable|warn|disable'");
        shader.extensions.push_back("#extension " + m[1].str() + " : " + m[2].str());
    }

    void expand(size_t id, int depth)
    {
        const std::vector<std::string> lines = shader.source.lines[id]; // a copy: lines grows
        const std::vector<std::string> code = strip_comments(lines);
        int conditional_depth = 0;
        // std::regex recurses per character: only short lines go through it (kMaxRegexLine).
        static const std::regex include_re(R"(^\s*#\s*include\s*\"([^\"]*)\"\s*$)");
        for (size_t i = 0; i < lines.size(); ++i) {
            std::smatch m;
            const std::string directive = directive_name(code[i]);
            if (directive == "if" || directive == "ifdef" || directive == "ifndef")
                ++conditional_depth;
            if (directive == "endif")
                --conditional_depth;
            if (directive == "version") {
                check_version(code[i], where(id, i), id == 0 && i == 0);
                shader.source.text += "\n"; // dropped, the line count kept
                continue;
            }
            if (directive == "extension") {
                add_extension(code[i], where(id, i));
                shader.source.text += "\n"; // moved before onlab's code, the line count kept
                continue;
            }
            if (directive == "line")
                throw UsageError(where(id, i) + ": #line is not allowed (it would break the "
                                                "file:line of every message)");
            if (directive != "include") {
                shader.source.text += lines[i] + '\n';
                continue;
            }
            if (code[i].size() > kMaxRegexLine)
                throw UsageError(where(id, i) + ": an #include line longer than " +
                                 std::to_string(kMaxRegexLine) + " characters");
            if (!std::regex_match(code[i], m, include_re))
                throw UsageError(where(id, i) + ": #include needs a quoted \"file\"");
            if (conditional_depth > 0)
                throw UsageError(where(id, i) + ": #include inside #if/#ifdef is not supported "
                                                "(includes expand unconditionally)");
            const size_t before = shader.source.files.size();
            const size_t child = resolve(id, i, m[1].str(), depth);
            if (child < before) { // already in: an empty line keeps the numbering
                shader.source.text += "\n";
                continue;
            }
            shader.source.text += line_directive(1, child);
            expand(child, depth + 1);
            shader.source.text += line_directive(i + 2, id);
        }
    }
};

} // namespace

UserShader load_user_shader(const std::string& path, const UserLimits& limits)
{
    UserShader shader;
    shader.path = path;
    shader.declaration = std::string(kUserBrdfSignature) + ";";
    shader.compile_seconds = limits.compile_seconds;
    const std::string shown = printable(cut_text(path, 200));
    if (path.empty())
        throw UsageError("file:: the user shader needs a path");
    std::error_code error;
    const fs::path real = fs::canonical(path, error);
    if (error)
        throw UsageError(shown + ": cannot open (" + error.message() + ")");
    // The folder of the file as given: a symbolic link to the file does not open another folder.
    const fs::path folder = fs::canonical(fs::absolute(path).parent_path(), error);
    if (error)
        throw UsageError(shown + ": cannot open its folder (" + error.message() + ")");
    // A link in a pull request (shader.glsl -> /etc/passwd) would have its target's lines quoted
    // by compile errors: the file given stays in its folder too.
    if (!is_inside(real, folder))
        throw UsageError(shown + ": a symbolic link to a file outside its folder, refused");
    check_not_hidden(real.lexically_relative(folder), shown + ": refused: ");
    UserExpander expander{limits, folder, fs::path(path).parent_path(), shader, {}, {}, 0};
    expander.add_file(real, fs::path(path).filename(), shown, shown);
    shader.source.text = line_directive(1, 0);
    expander.expand(0, 0);
    check_user_source(shader);
    return shader;
}

void check_user_params(const std::vector<UserShader>& shaders, const UserParams& values)
{
    for (const auto& [name, value] : values) {
        bool known = false;
        std::vector<std::string> names;
        for (const UserShader& s : shaders)
            for (const UserParam& p : s.params) {
                names.push_back(p.name);
                if (p.name != name)
                    continue;
                known = true;
                if (!(value >= p.min && value <= p.max))
                    throw UsageError("--param " + name + "=" + format_number(value) +
                                     ": outside [" + format_number(p.min) + ", " +
                                     format_number(p.max) + "], the range declared at " + p.file +
                                     ":" + std::to_string(p.line));
            }
        if (!known)
            throw UsageError("--param " + printable(cut_text(name, 64)) + ": unknown" +
                             did_you_mean(name, names) +
                             (names.empty() ? " (no user model declares a parameter)"
                                            : " (declared: " + join(names) + ")"));
    }
}

void parse_user_param(const std::string& text, UserParams& values)
{
    const size_t eq = text.find('=');
    const std::string shown = "--param '" + printable(cut_text(text, 120)) + "'";
    if (eq == std::string::npos || eq == 0)
        throw UsageError(shown + ": expected NAME=VALUE");
    const std::string name = text.substr(0, eq);
    const std::optional<double> value = parse_finite(text.substr(eq + 1));
    if (!value)
        throw UsageError(shown + ": the value is not a finite number");
    values[name] = *value; // a later one overrides, as every option of onlab's does
}

namespace {

double value_of(const UserParam& p, const UserParams& values)
{
    const auto it = values.find(p.name);
    return it == values.end() ? p.value : it->second;
}

} // namespace

void set_user_uniforms(const gl::Program& program, const UserShader& shader,
                       const UserParams& values)
{
    for (const UserParam& p : shader.params) // -1 (optimised out) is ignored by GL
        glUniform1f(program.uniform(p.name.c_str()), static_cast<float>(value_of(p, values)));
}

std::string describe_user_params(const UserShader& shader, const UserParams& values)
{
    std::string text;
    for (const UserParam& p : shader.params)
        text += (text.empty() ? "" : ", ") + p.name + "=" + format_number(value_of(p, values)) +
                (values.count(p.name) ? "" : " (default)");
    return text.empty() ? "none" : text;
}

} // namespace onlab
