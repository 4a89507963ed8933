// Command-line value parsing.
#include "base/parse.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

#include "base/errors.h"
#include "base/format.h"
#include "base/numbers.h"

namespace onlab {

namespace {

std::vector<std::string> split(const std::string& text, char sep)
{
    std::vector<std::string> parts;
    size_t start = 0;
    while (true) {
        const size_t at = text.find(sep, start);
        parts.push_back(text.substr(start, at - start));
        if (at == std::string::npos)
            return parts;
        start = at + 1;
    }
}

[[noreturn]] void bad(const std::string& option, const std::string& text, const std::string& why)
{
    throw UsageError(option + " '" + text + "': " + why);
}

// The code point of the UTF-8 sequence at text[i] and its length, or length 0 where the bytes
// are no valid UTF-8 (a stray continuation byte, a cut sequence, an overlong form, a surrogate, a
// value past U+10FFFF).
std::pair<char32_t, size_t> decode_utf8(const std::string& text, size_t i)
{
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    const size_t length = lead >= 0xf0 ? 4 : lead >= 0xe0 ? 3 : lead >= 0xc0 ? 2 : 0;
    if (length == 0 || lead > 0xf4 || i + length > text.size())
        return {0, 0};
    char32_t cp = lead & (0x7f >> length);
    for (size_t k = 1; k < length; ++k) {
        if ((byte(i + k) & 0xc0) != 0x80)
            return {0, 0};
        cp = (cp << 6) | (byte(i + k) & 0x3f);
    }
    const char32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < least[length] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
        return {0, 0};
    return {cp, length};
}

// C1 controls, and the format characters that reorder or hide text on a terminal or a CI log
// page: bidi embeddings, overrides and isolates (the "Trojan Source" ones), marks, zero-width
// characters, line and paragraph separators, the byte-order mark.
bool is_hidden_control(char32_t cp)
{
    return (cp >= 0x80 && cp <= 0x9f) || cp == 0x061c || (cp >= 0x200b && cp <= 0x200f) ||
           (cp >= 0x2028 && cp <= 0x202e) || (cp >= 0x2060 && cp <= 0x2069) || cp == 0xfeff;
}

} // namespace

std::string printable(const std::string& text)
{
    std::string out;
    for (size_t i = 0; i < text.size();) {
        const auto u = static_cast<unsigned char>(text[i]);
        if (u >= 0x20 && u < 0x7f) {
            out += text[i++];
        } else if (u == '\n' || u == '\r' || u == '\t') {
            out += u == '\n' ? "\\n" : u == '\r' ? "\\r" : "\\t";
            ++i;
        } else if (u < 0x80) { // the other C0 controls and DEL
            out += format_text("\\u%04x", u);
            ++i;
        } else if (const auto [cp, length] = decode_utf8(text, i); length == 0) {
            out += format_text("\\x%02x", u); // not UTF-8: the byte, as a byte
            ++i;
        } else {
            if (is_hidden_control(cp))
                out += format_text("\\u%04x", static_cast<unsigned>(cp));
            else
                out.append(text, i, length);
            i += length;
        }
    }
    return out;
}

std::string cut_text(const std::string& text, size_t max)
{
    return text.size() <= max ? text : text.substr(0, max) + "...";
}

std::optional<double> parse_finite(const std::string& text)
{
    // Decimal or scientific notation only: std::from_chars takes no hex floats, signs other than
    // a leading minus, or spaces, and says when a value is out of range.
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+' && last - first > 1 && first[1] != '-')
        ++first; // from_chars takes no '+', and "+-1" is not a number
    double value = 0;
    const auto [end, error] = std::from_chars(first, last, value, std::chars_format::general);
    if (first != last && error == std::errc() && end == last && std::isfinite(value))
        return value;
    return std::nullopt;
}

namespace {

std::string lower(std::string s)
{
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// Levenshtein distance: insertions, deletions and substitutions, one row at a time.
size_t edit_distance(const std::string& a, const std::string& b)
{
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

} // namespace

std::string closest_name(const std::string& word, const std::vector<std::string>& known)
{
    const std::string w = lower(word);
    // Dashes aside in the length: "--sigma" is a word of 5 letters, like "sigma".
    const size_t letters = w.size() - std::min(w.find_first_not_of('-'), w.size());
    const size_t allowed = letters <= 4 ? 1 : 2;
    std::string best;
    size_t best_distance = allowed + 1;
    for (const std::string& name : known) {
        const size_t d = edit_distance(w, lower(name));
        if (d < best_distance) {
            best = name;
            best_distance = d;
        }
    }
    if (!best.empty() || letters < 2)
        return best;
    for (const std::string& name : known) // "--sig" for "--sigmas", if nothing else begins so
        if (lower(name).rfind(w, 0) == 0) {
            if (!best.empty())
                return "";
            best = name;
        }
    return best;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& known)
{
    const std::string name = closest_name(word, known);
    return name.empty() ? "" : " (did you mean '" + name + "'?)";
}

int parse_whole(const std::string& option, const std::string& text, int min, int max)
{
    const std::optional<double> v = parse_finite(text);
    if (!v || *v != std::floor(*v) || *v < min || *v > max)
        bad(option, text,
            "expected a whole number from " + std::to_string(min) + " to " + std::to_string(max));
    return static_cast<int>(*v);
}

int parse_positive_int(const std::string& option, const std::string& text, int max)
{
    return parse_whole(option, text, 1, max);
}

std::pair<int, int> parse_whole_pair(const std::string& option, const std::string& text, int min,
                                     int max, const std::string& form)
{
    const std::vector<std::string> parts = split(text, 'x');
    const auto whole = [&](const std::string& part) {
        const std::optional<double> v = parse_finite(part);
        return v && *v == std::floor(*v) && *v >= min && *v <= max ? v : std::nullopt;
    };
    const std::optional<double> a = parts.size() == 2 ? whole(parts[0]) : std::nullopt;
    const std::optional<double> b = parts.size() == 2 ? whole(parts[1]) : std::nullopt;
    if (!a || !b)
        bad(option, text,
            "expected " + form + ", whole numbers from " + std::to_string(min) + " to " +
                std::to_string(max));
    return {static_cast<int>(*a), static_cast<int>(*b)};
}

Size parse_size(const std::string& option, const std::string& text)
{
    const std::vector<std::string> parts = split(text, 'x');
    if (parts.size() != 2)
        bad(option, text, "expected WIDTHxHEIGHT, for example 1280x720");
    const auto whole = [](const std::string& part) {
        const std::optional<double> v = parse_finite(part);
        return v && *v == std::floor(*v) && *v >= 1 && *v <= 1 << 20 ? v : std::nullopt;
    };
    const std::optional<double> w = whole(parts[0]), h = whole(parts[1]);
    if (!w || !h)
        bad(option, text, "width and height must be whole numbers from 1 up");
    return {static_cast<int>(*w), static_cast<int>(*h)};
}

namespace {

// A comma-separated list of finite numbers called `what`; `out_of_range` says why a value is
// refused (empty when it is fine).
template <typename Check>
std::vector<double> parse_number_list(const std::string& option, const std::string& text,
                                      const char* what, Check out_of_range)
{
    std::vector<double> values;
    for (const std::string& part : split(text, ',')) {
        const std::optional<double> v = parse_finite(part);
        if (!v)
            bad(option, text, std::string(what) + " '" + part + "' is not a finite number");
        const std::string why = out_of_range(*v);
        if (!why.empty())
            bad(option, text, std::string(what) + " " + part + " " + why);
        values.push_back(*v);
    }
    return values;
}

} // namespace

std::vector<double> parse_sigmas(const std::string& option, const std::string& text)
{
    return parse_number_list(option, text, "sigma", [](double s) {
        return s < 0           ? "is negative (sigma is a standard deviation)"
               : s > kMaxSigma ? "is above 1e6 (onlab's largest sigma, in radians)"
                               : "";
    });
}

std::vector<double> parse_bounded_list(const std::string& option, const std::string& text,
                                       const char* what, double max, const std::string& why_above)
{
    return parse_number_list(option, text, what, [&](double v) {
        return v < 0 ? std::string("is negative") : v > max ? why_above : std::string();
    });
}

std::vector<int> parse_indices(const std::string& option, const std::string& text, int count,
                               const char* what)
{
    if (count == 0)
        bad(option, text, std::string("there is no ") + what + " to choose");
    const std::string range =
        "is not a " + std::string(what) + " number from 0 to " + std::to_string(count - 1);
    std::vector<int> indices;
    for (double v : parse_number_list(option, text, what, [&](double i) {
             return i < 0 || i >= count || i != std::floor(i) ? range : std::string();
         }))
        indices.push_back(static_cast<int>(v));
    return indices;
}

std::vector<double> parse_incidence_angles(const std::string& option, const std::string& text)
{
    return parse_number_list(option, text, "angle", [](double a) {
        return a < 0 || a >= kPi / 2 ? "must be within [0, pi/2) radians (at pi/2 no light arrives)"
                                     : "";
    });
}

LightAngles parse_light(const std::string& option, const std::string& text)
{
    const std::vector<std::string> parts = split(text, ',');
    const std::optional<double> theta = parts.size() == 2 ? parse_finite(parts[0]) : std::nullopt;
    const std::optional<double> phi = parts.size() == 2 ? parse_finite(parts[1]) : std::nullopt;
    if (!theta || !phi)
        bad(option, text, "expected THETA_DEG,PHI_DEG, for example 45,135");
    if (*theta < 0 || *theta > 180)
        bad(option, text, "theta " + parts[0] + " must be within [0, 180] degrees");
    return {*theta, *phi};
}

double parse_rho(const std::string& option, const std::string& text)
{
    const std::optional<double> rho = parse_finite(text);
    if (!rho || *rho < 0 || *rho > 1)
        bad(option, text, "the albedo must be a number within [0, 1]");
    return *rho;
}

} // namespace onlab
