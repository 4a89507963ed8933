// Token-level checks of a user's shader: no identifier of onlab's, user_brdf as documented, and
// every uniform a float parameter with its range and default.
#include "user/user_shader_checks.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <regex>

#include "base/errors.h"
#include "base/parse.h"

namespace onlab {

namespace {

struct Token {
    std::string text;
    size_t file, line; // id and 0-based line
    bool directive;    // on a preprocessor line
};

// `# include ...`: the only line where GLSL has a quoted string (a stray quote elsewhere must
// hide no name from the checks).
bool is_include_line(const std::string& line)
{
    size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos || line[i] != '#')
        return false;
    i = line.find_first_not_of(" \t", i + 1);
    return i != std::string::npos && line.compare(i, 7, "include") == 0;
}

constexpr size_t kMaxAnnotation = 256; // what of an @param line the regex sees

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Identifiers, numbers and one-character punctuation of a comment-stripped line; the quoted
// name of an #include is skipped (it is a path, not GLSL).
void tokenize_line(const std::string& code, size_t file, size_t line, std::vector<Token>& out)
{
    size_t i = code.find_first_not_of(" \t\r");
    const bool directive = i != std::string::npos && code[i] == '#';
    const bool include = is_include_line(code);
    while (i < code.size()) {
        const char c = code[i];
        size_t end = i + 1;
        if (c == '"' && include) {
            end = code.find('"', i + 1);
            i = end == std::string::npos ? code.size() : end + 1;
            continue;
        }
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
            continue;
        }
        if (is_ident_start(c)) {
            while (end < code.size() && is_ident_char(code[end]))
                ++end;
        } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                   (c == '.' && i + 1 < code.size() &&
                    std::isdigit(static_cast<unsigned char>(code[i + 1])))) {
            while (end < code.size() && (is_ident_char(code[end]) || code[end] == '.' ||
                                         ((code[end] == '+' || code[end] == '-') &&
                                          (code[end - 1] == 'e' || code[end - 1] == 'E'))))
                ++end;
        }
        out.push_back({code.substr(i, end - i), file, line, directive});
        i = end;
    }
}

std::string where(const UserShader& s, const Token& t)
{
    return s.source.display_name(t.file) + ":" + std::to_string(t.line + 1);
}

void check_reserved_prefix(const UserShader& s, const std::vector<Token>& tokens)
{
    for (const Token& t : tokens)
        if (t.text.rfind("onlab_", 0) == 0 || t.text.rfind("ONLAB_", 0) == 0)
            throw UsageError(where(s, t) + ": '" + cut_text(t.text, 64) +
                             "' starts with onlab_ or ONLAB_, the prefix reserved for onlab's "
                             "own GLSL: rename it");
}

// `##` builds a name from pieces (C(onlab,_x)) and a line ending in `\` joins two lines (onl\ +
// ab_x; a `//` comment's too): either would take a name past the reserved-prefix check.
void check_no_splicing(const UserShader& s, size_t id, const std::vector<std::string>& code)
{
    const std::vector<std::string>& raw = s.source.lines[id];
    for (size_t line = 0; line < raw.size(); ++line) {
        const std::string at = s.source.display_name(id) + ":" + std::to_string(line + 1);
        const size_t last = raw[line].find_last_not_of("\r");
        if (last != std::string::npos && raw[line][last] == '\\')
            throw UsageError(at + ": a line ending in '\\' (a line continuation) is not "
                                  "allowed: it could splice a name past the onlab_ check");
        if (code[line].find("##") != std::string::npos)
            throw UsageError(at + ": '##' (token pasting) is not allowed: it could build a name "
                                  "past the onlab_ check");
    }
}

// A file that ends inside an #if would swallow the rest of the file that includes it, and leave
// the driver's message far from the cause: each file must close what it opens (includes inside
// #if are refused).
void check_closed(const UserShader& s, const std::vector<Token>& t)
{
    std::vector<const Token*> open; // the #if lines not yet closed, of the current file
    for (size_t k = 0; k <= t.size(); ++k) {
        if (!open.empty() && (k == t.size() || t[k].file != open.back()->file))
            throw UsageError(where(s, *open.back()) + ": this #if has no #endif in its file");
        if (k == t.size())
            break;
        if (!t[k].directive || t[k].text != "#" || k + 1 == t.size() ||
            t[k + 1].line != t[k].line || t[k + 1].file != t[k].file)
            continue;
        const std::string& d = t[k + 1].text;
        if (d == "if" || d == "ifdef" || d == "ifndef")
            open.push_back(&t[k]);
        else if (d == "endif" && open.empty())
            throw UsageError(where(s, t[k]) + ": an #endif with no #if in its file");
        else if (d == "endif")
            open.pop_back();
    }
}

bool is_qualifier(const std::string& w)
{
    return w == "const" || w == "in" || w == "highp" || w == "mediump" || w == "lowp";
}

// "float user_brdf(vec3, float)": the types of a declaration, for the message.
std::string declared_types(const std::vector<Token>& t, size_t name, size_t close,
                           std::vector<std::string>& types)
{
    std::string text = t[name - 1].text + " user_brdf(";
    std::vector<std::string> words;
    const auto flush = [&] {
        size_t k = 0;
        while (k < words.size() && is_qualifier(words[k]))
            ++k;
        std::string type = k < words.size() ? words[k] : ""; // out, inout: shown as the type
        if (words.size() - k > 2)
            type += " ..."; // an array or more
        types.push_back(type);
        text += (types.size() > 1 ? ", " : "") + type;
        words.clear();
    };
    for (size_t k = name + 2; k < close; ++k) {
        if (t[k].text == ",")
            flush();
        else
            words.push_back(t[k].text);
    }
    if (!words.empty() || !types.empty())
        flush();
    return cut_text(text + ")", 160);
}

void check_user_brdf(const UserShader& s, const std::vector<Token>& t)
{
    const std::vector<std::string> expected = {"vec3", "vec3", "vec3", "float", "vec3"};
    bool defined = false;
    for (size_t k = 1; k + 1 < t.size(); ++k) {
        // A word before `user_brdf(` is a declaration's type, unless it is a statement's keyword
        // (`return user_brdf(...)`, `else user_brdf(...);`): a call.
        const std::string& before = t[k - 1].text;
        if (t[k].text != "user_brdf" || t[k].directive || t[k + 1].text != "(" ||
            !is_ident_start(before[0]) || before == "return" || before == "else" || before == "do")
            continue;
        // A parameter list holds no parenthesis: the scan stops at one too, so that no token is
        // scanned twice (a megabyte of `a user_brdf(` would otherwise take quadratic time).
        size_t close = k + 2;
        while (close < t.size() && t[close].text != ")" && t[close].text != "{" &&
               t[close].text != ";" && t[close].text != "(")
            ++close;
        if (close + 1 >= t.size() || t[close].text != ")" ||
            (t[close + 1].text != "{" && t[close + 1].text != ";"))
            continue; // not a declaration
        std::vector<std::string> types;
        const std::string found = declared_types(t, k, close, types);
        if (t[k - 1].text != "vec3" || types != expected)
            throw UsageError(where(s, t[k]) + ": user_brdf must be declared '" +
                             kUserBrdfSignature + "', not '" + printable(found) + "'");
        defined = defined || t[close + 1].text == "{";
    }
    if (!defined)
        throw UsageError(s.source.display_name(0) + ": no user_brdf: the file must define " +
                         kUserBrdfSignature);
}

// `uniform float NAME; // @param(MIN, MAX, DEFAULT)` on one line, else a refusal.
UserParam parse_uniform(const UserShader& s, const std::vector<Token>& t, size_t k)
{
    const std::string at = where(s, t[k]);
    const std::string form = "uniform float NAME; // @param(MIN, MAX, DEFAULT)";
    size_t j = k + 1;
    while (j < t.size() && (t[j].text == "highp" || t[j].text == "mediump" || t[j].text == "lowp"))
        ++j;
    if (j + 2 >= t.size() || t[j].text != "float" || !is_ident_start(t[j + 1].text[0]) ||
        t[j + 2].text != ";" || t[j + 2].line != t[k].line || t[j + 2].file != t[k].file)
        throw UsageError(at + ": a user shader's uniforms must each be '" + form +
                         "' on one line (float only)");
    UserParam p{
        t[j + 1].text, 0, 0, 0, static_cast<int>(t[k].line + 1), s.source.display_name(t[k].file)};
    const std::string& raw = s.source.lines[t[k].file][t[k].line];
    static const std::regex param_re(
        R"(^@param\s*\(\s*([^,()\s]+)\s*,\s*([^,()\s]+)\s*,\s*([^,()\s]+)\s*\))");
    const size_t comment = raw.find("//", raw.find(';'));
    const size_t pos = comment == std::string::npos ? comment : raw.find("@param", comment);
    // The annotation itself is short: a bounded piece of the line goes to the regex.
    const std::string annotation = pos == std::string::npos ? "" : raw.substr(pos, kMaxAnnotation);
    std::smatch m;
    const bool matched = std::regex_search(annotation, m, param_re);
    if (!matched && pos != std::string::npos && raw.size() - pos > kMaxAnnotation)
        throw UsageError(at + ": the @param annotation of '" + p.name + "' is longer than " +
                         std::to_string(kMaxAnnotation) + " characters: write it shorter");
    if (!matched)
        throw UsageError(at + ": uniform '" + p.name +
                         "' has no annotation: write 'uniform float " + p.name +
                         "; // @param(MIN, MAX, DEFAULT)'");
    const std::optional<double> min = parse_finite(m[1].str()), max = parse_finite(m[2].str()),
                                value = parse_finite(m[3].str());
    if (!min || !max || !value)
        throw UsageError(at + ": @param of '" + p.name +
                         "' needs three finite numbers (MIN, MAX, " + "DEFAULT)");
    p.min = *min;
    p.max = *max;
    p.value = *value;
    if (!(p.min <= p.value && p.value <= p.max))
        throw UsageError(at + ": @param(MIN, MAX, DEFAULT) of '" + p.name +
                         "' needs MIN <= DEFAULT <= MAX");
    return p;
}

void collect_params(UserShader& s, const std::vector<Token>& t)
{
    std::map<std::string, size_t> index; // name -> its place in s.params: a look-up, not a scan
    const Token* last_uniform = nullptr;
    for (size_t k = 0; k < t.size(); ++k) {
        if (t[k].text != "uniform" || t[k].directive)
            continue;
        // A line's annotation is its one uniform's (and reading it once a line keeps the scan
        // linear: 45 000 uniforms on one megabyte-long line would each scan the line again).
        if (last_uniform && last_uniform->file == t[k].file && last_uniform->line == t[k].line)
            throw UsageError(where(s, t[k]) + ": one uniform a line: each has its own "
                                              "'// @param(MIN, MAX, DEFAULT)'");
        last_uniform = &t[k];
        UserParam p = parse_uniform(s, t, k);
        if (const auto first = index.find(p.name); first != index.end()) {
            const UserParam& q = s.params[first->second];
            throw UsageError(where(s, t[k]) + ": uniform '" + p.name +
                             "' declared twice (first at " + q.file + ":" + std::to_string(q.line) +
                             ")");
        }
        index.emplace(p.name, s.params.size());
        s.params.push_back(std::move(p));
    }
}

} // namespace

std::vector<std::string> strip_comments(const std::vector<std::string>& lines, size_t* open_line)
{
    size_t opened = 0;
    std::vector<std::string> out;
    out.reserve(lines.size());
    bool in_block = false;
    for (const std::string& line : lines) {
        std::string code = line;
        bool in_quote = false;
        const bool include = !in_block && is_include_line(line);
        for (size_t i = 0; i < code.size(); ++i) {
            const bool two = i + 1 < code.size();
            if (in_block) {
                if (two && code[i] == '*' && code[i + 1] == '/') {
                    code[i] = code[i + 1] = ' ';
                    in_block = false;
                    ++i;
                } else {
                    code[i] = ' ';
                }
            } else if (code[i] == '"' && include) {
                in_quote = !in_quote;
            } else if (!in_quote && two && code[i] == '/' && code[i + 1] == '/') {
                code.replace(i, std::string::npos, code.size() - i, ' ');
                break;
            } else if (!in_quote && two && code[i] == '/' && code[i + 1] == '*') {
                code[i] = code[i + 1] = ' ';
                in_block = true;
                opened = out.size();
                ++i;
            }
        }
        out.push_back(std::move(code));
    }
    if (open_line)
        *open_line = in_block ? opened : std::string::npos;
    return out;
}

void check_version(const std::string& code, const std::string& where, bool first_line)
{
    if (!first_line)
        throw UsageError(where + ": #version belongs on line 1 of the file given, only");
    static const std::regex version_re(R"(^\s*#\s*version\s+330(\s+core)?\s*$)");
    if (code.size() > kMaxRegexLine || !std::regex_match(code, version_re))
        throw UsageError(where + ": only '#version 330 core' is supported (onlab compiles GLSL "
                                 "330)");
}

void check_user_source(UserShader& s)
{
    std::vector<Token> tokens;
    for (size_t id = 0; id < s.source.lines.size(); ++id) {
        size_t open_comment = 0;
        const std::vector<std::string> code = strip_comments(s.source.lines[id], &open_comment);
        if (open_comment != std::string::npos)
            throw UsageError(s.source.display_name(id) + ":" + std::to_string(open_comment + 1) +
                             ": this /* comment is not closed in its file");
        check_no_splicing(s, id, code);
        for (size_t line = 0; line < code.size(); ++line)
            tokenize_line(code[line], id, line, tokens);
    }
    check_reserved_prefix(s, tokens);
    check_closed(s, tokens);
    collect_params(s, tokens);
    check_user_brdf(s, tokens);
}

} // namespace onlab
