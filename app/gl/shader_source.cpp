// #include expansion and message mapping, after Filament's filamat Includes.cpp.
#include "gl/shader_source.h"

#include <fstream>
#include <regex>
#include <sstream>
#include <unistd.h>

#include "base/errors.h"
#include "base/files.h"
#include "base/parse.h"

namespace fs = std::filesystem;

namespace onlab {

namespace {

constexpr int kMaxIncludeDepth = 16;
constexpr const char* kVirtualBrdf = "onlab:brdf";
constexpr const char* kBuiltinBrdf = "brdf/dispatch.glsl";
constexpr size_t kMaxQuote = 160; // of a user's source line in a message

std::string display_path(const std::string& relative) { return "glsl/" + relative; }

std::vector<std::string> read_lines(const fs::path& path)
{
    std::ifstream in(path);
    if (!in)
        return {};
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

// `#include "x"` at the start of a line that is not inside a block comment; returns x or "".
std::string include_target(const std::string& line, bool& in_block_comment)
{
    const bool starts_in_comment = in_block_comment;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
        if (!in_block_comment && line[i] == '/' && line[i + 1] == '/')
            break;
        if (!in_block_comment && line[i] == '/' && line[i + 1] == '*') {
            in_block_comment = true;
            ++i;
        } else if (in_block_comment && line[i] == '*' && line[i + 1] == '/') {
            in_block_comment = false;
            ++i;
        }
    }
    if (starts_in_comment)
        return "";
    static const std::regex include_re(R"(^\s*#\s*include\s+\"([^\"]+)\"\s*(//.*)?$)");
    std::smatch m;
    return std::regex_match(line, m, include_re) ? m[1].str() : "";
}

// The user's expanded text appended with its file ids moved past onlab's. The loader's #line
// lines are renumbered; one of the user's own (which the loader refuses, but only as its own
// reading of the text finds it) could only misname the user's lines, as it comes after onlab's.
void splice_user(ExpandedSource& out, const ExpandedSource& user)
{
    const size_t offset = out.files.size();
    for (size_t i = 0; i < user.files.size(); ++i) {
        out.files.push_back(user.files[i]);
        out.lines.push_back(user.lines[i]);
        out.from_user.push_back(true);
    }
    // The loader's numbers fit (ids < 1000, lines < kLineStride); longer digits are no line of
    // its own, and would overflow stoul.
    static const std::regex line_re(R"(^#line (\d{1,9}) (\d{1,4})$)");
    std::istringstream in(user.text);
    for (std::string line; std::getline(in, line);) {
        std::smatch m; // the loader's own #line lines are short; a long line is none of them
        if (line.size() < 64 && std::regex_match(line, m, line_re)) {
            const size_t id = std::stoul(m[2].str()) + offset;
            out.text += line_directive(std::stoul(m[1].str()) % kLineStride, id);
        } else {
            out.text += line + '\n';
        }
    }
}

struct Expander {
    const ShaderLibrary& library;
    ExpandedSource& out;
    const UserBrdf* user;
    bool user_brdf_declared = false;

    int file_id(const std::string& relative)
    {
        for (size_t i = 0; i < out.files.size(); ++i)
            if (!out.is_user_file(i) && out.files[i] == relative)
                return static_cast<int>(i);
        return -1;
    }

    // "onlab:brdf" for a user program: the user's declaration here, the user's file after the
    // last line of onlab's (load). The preprocessor and the compiler read in order, so nothing
    // the user writes (a macro, a declaration, a #line, a comment or line end read otherwise than
    // onlab's checks read it) can reach onlab's main, which is compiled before a byte of it.
    void declare_user_brdf(size_t resume_line, int id)
    {
        out.text += user->declaration + "\n";
        out.text += line_directive(resume_line, id);
        user_brdf_declared = true;
    }

    // Appends the file's lines from first_line on (0-based), expanding includes.
    void expand(const std::string& relative, int id, size_t first_line, int depth)
    {
        const std::vector<std::string> lines = out.lines[id]; // a copy: out.lines grows below
        bool in_comment = false;
        int conditional_depth = 0;
        static const std::regex if_re(R"(^\s*#\s*if(n?def)?\b.*)"),
            endif_re(R"(^\s*#\s*endif\b.*)");
        for (size_t i = 0; i < lines.size(); ++i) {
            const bool was_in_comment = in_comment;
            const std::string target = include_target(lines[i], in_comment);
            if (!was_in_comment && std::regex_match(lines[i], if_re))
                ++conditional_depth;
            if (!was_in_comment && std::regex_match(lines[i], endif_re))
                --conditional_depth;
            if (i < first_line)
                continue;
            if (target.empty()) {
                out.text += lines[i] + '\n';
                continue;
            }
            const std::string where = display_path(relative) + ":" + std::to_string(i + 1);
            // The preprocessor skips #line in an inactive block, which would shift every line
            // after it; includes are expanded unconditionally, so they must stand outside #if.
            if (conditional_depth > 0)
                throw UsageError(where + ": #include inside #if/#ifdef is not supported (includes "
                                         "expand unconditionally)");
            if (depth + 1 > kMaxIncludeDepth)
                throw UsageError(where + ": #include nested deeper than " +
                                 std::to_string(kMaxIncludeDepth) + " (a cycle?)");
            if (target == kVirtualBrdf && user) {
                declare_user_brdf(i + 2, id);
                continue;
            }
            const std::string child = target == kVirtualBrdf
                                          ? std::string(kBuiltinBrdf)
                                          : (fs::path(relative).parent_path() / target)
                                                .lexically_normal()
                                                .generic_string();
            if (file_id(child) >= 0) { // included once per program, like #pragma once
                out.text += "\n";
                continue;
            }
            const fs::path child_path = library.path_of(child);
            std::vector<std::string> child_lines = read_lines(child_path);
            if (child_lines.empty() && !fs::is_regular_file(child_path))
                throw UsageError(where + ": cannot open #include \"" + target + "\" (" +
                                 child_path.string() + ")");
            out.files.push_back(child);
            out.lines.push_back(std::move(child_lines));
            out.from_user.push_back(false);
            const int child_id = static_cast<int>(out.files.size()) - 1;
            if (out.lines.back().size() >= kLineStride)
                throw UsageError(display_path(child) + ": longer than " +
                                 std::to_string(kLineStride - 1) + " lines");
            out.text += line_directive(1, child_id);
            expand(child, child_id, 0, depth + 1);
            out.text += line_directive(i + 2, id);
        }
    }
};

} // namespace

ShaderLibrary::ShaderLibrary(fs::path root, fs::path overlay)
    : root_(std::move(root)), overlay_(std::move(overlay))
{
    if (!fs::is_directory(root_))
        throw UsageError("glsl directory '" + root_.string() + "' does not exist");
    if (!overlay_.empty() && !fs::is_directory(overlay_))
        throw UsageError("shader overlay directory '" + overlay_.string() + "' does not exist");
}

fs::path ShaderLibrary::path_of(const std::string& relative) const
{
    if (!overlay_.empty() && fs::is_regular_file(overlay_ / relative))
        return overlay_ / relative;
    return root_ / relative;
}

ExpandedSource ShaderLibrary::load(const std::string& relative_path,
                                   const std::vector<std::string>& defines,
                                   const UserBrdf* user) const
{
    ExpandedSource out;
    std::vector<std::string> lines = read_lines(path_of(relative_path));
    if (lines.empty())
        throw UsageError("cannot read shader '" + path_of(relative_path).string() + "'");
    if (lines[0].rfind("#version", 0) != 0)
        throw UsageError(display_path(relative_path) + ":1: the first line must be #version");
    out.files.push_back(relative_path);
    out.lines.push_back(std::move(lines));
    out.from_user.push_back(false);
    // Variant defines go right after #version, the only line that must precede them.
    out.text = out.lines[0][0] + "\n";
    for (const std::string& d : defines)
        out.text += "#define " + d + "\n";
    if (user) {
        out.text += "#define ONLAB_USER_MODEL 1\n";
        for (const std::string& e : user->extensions) // checked by the loader: a name, a behaviour
            out.text += e + "\n";
    }
    out.text += line_directive(2, 0);
    Expander expander{*this, out, user};
    expander.expand(relative_path, 0, 1, 0);
    if (expander.user_brdf_declared) // the user's text last, after every line of onlab's
        splice_user(out, user->source);
    return out;
}

std::string line_directive(size_t line, size_t id)
{
    return "#line " + std::to_string(id * kLineStride + line) + " " + std::to_string(id) + "\n";
}

std::string ExpandedSource::display_name(size_t id) const
{
    return is_user_file(id) ? printable(files[id]) : display_path(files[id]);
}

bool ExpandedSource::has_user_file() const
{
    for (const bool u : from_user)
        if (u)
            return true;
    return false;
}

std::string ExpandedSource::translate_log(const std::string& driver_log) const
{
    // Mesa writes "SOURCE:LINE(COLUMN): error: ..."; others "SOURCE:LINE: ..." or
    // "SOURCE(LINE) : ..." (NVIDIA).
    static const std::regex mesa_re(R"(^\s*(\d+)(?::(\d+)(?:\(\d+\))?|\((\d+)\)) ?: (.*)$)");
    std::istringstream in(driver_log);
    std::string result;
    // A line the pattern does not map: kept as it is, or in a user program only the first, cut.
    const auto keep_unmapped = [&](const std::string& line) {
        if (!has_user_file())
            result += line + '\n';
        else if (result.empty())
            result = printable(cut_text(line, 2 * kMaxQuote)) + '\n';
    };
    for (std::string line; std::getline(in, line);) {
        if (line.empty())
            continue;
        // A driver's line may quote a user's megabyte-long name; std::regex recurses per
        // character, so the pattern sees a bounded piece.
        if (line.size() > 2048)
            line = line.substr(0, 2048) + "...";
        std::smatch m;
        if (!std::regex_match(line, m, mesa_re)) {
            keep_unmapped(line);
            continue;
        }
        const size_t encoded = std::stoul(m[2].matched ? m[2].str() : m[3].str());
        const size_t id = encoded >= kLineStride ? encoded / kLineStride : std::stoul(m[1].str());
        const size_t number = encoded % kLineStride;
        if (id >= files.size()) {
            keep_unmapped(line);
            continue;
        }
        const bool quotable = number >= 1 && number <= lines[id].size();
        if (has_user_file()) { // one line, and only the user's own source quoted
            std::string one = display_name(id) + ":" + std::to_string(number) + ": " +
                              printable(cut_text(m[4].str(), 2 * kMaxQuote));
            if (quotable && is_user_file(id))
                one += " (in: " + printable(cut_text(lines[id][number - 1], kMaxQuote)) + ")";
            return one;
        }
        result += display_path(files[id]) + ":" + std::to_string(number) + ": " + m[4].str() + '\n';
        if (quotable)
            result += "    " + lines[id][number - 1] + '\n';
    }
    if (!result.empty() && result.back() == '\n')
        result.pop_back();
    return result;
}

fs::path default_glsl_dir() { return installed_or_source("glsl", ONLAB_SOURCE_GLSL_DIR); }

} // namespace onlab
