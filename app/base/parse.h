// Parsing and validating command-line values; every failure is a UsageError naming the value.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace onlab {

struct Size {
    int width, height;
};

Size parse_size(const std::string& option, const std::string& text); // "1280x720"
std::vector<double> parse_sigmas(const std::string& option, const std::string& text);
// A list of numbers called `what` within [0, max]; `why_above` says why a larger one is refused.
std::vector<double> parse_bounded_list(const std::string& option, const std::string& text,
                                       const char* what, double max, const std::string& why_above);
// Indices into a list of `count` things called `what` ("row"): "0,2".
std::vector<int> parse_indices(const std::string& option, const std::string& text, int count,
                               const char* what);
// theta_i in radians within [0, pi/2): "0,0.5,1.2".
std::vector<double> parse_incidence_angles(const std::string& option, const std::string& text);
struct LightAngles {
    double theta_deg, phi_deg;
};
LightAngles parse_light(const std::string& option, const std::string& text); // "45,135"
double parse_rho(const std::string& option, const std::string& text);
int parse_whole(const std::string& option, const std::string& text, int min, int max);
// "AxB", two whole numbers from min to max each (bench --grid's ROWSxCOLUMNS); refused naming
// the option, the value and the form expected.
std::pair<int, int> parse_whole_pair(const std::string& option, const std::string& text, int min,
                                     int max, const std::string& form);
int parse_positive_int(const std::string& option, const std::string& text, int max); // min 1
// A lookup table's texels a side: a table needs 2 to interpolate; onlab's sin*tan table's
// default (render, eval, lut).
constexpr int kMinLutSize = 2, kMaxLutSize = 8192, kDefaultLutSize = 512;

// The largest sigma (radians) onlab takes from a user, everywhere (--sigmas, scene files, eval's
// CSV): far past where every model has converged (sigma^2/(sigma^2 + 0.09) is 1 to 1e-13), and a
// bound that keeps sigma^2 finite in float. The stability study probes beyond it on purpose.
constexpr double kMaxSigma = 1e6;

// Text from the user's input made safe for a one-line message: C0 and C1 controls, DEL and the
// characters that reorder or hide text (bidi overrides and isolates, zero-width ones, U+2028)
// written as JSON writes them ("\n", "\u001b", "\u202e"), bytes that are not UTF-8 as "\xff";
// so that nothing in a file's name or text splits, garbles or reorders the error line, nor starts
// a line of its own (a CI log command, "::error ...").
std::string printable(const std::string& text);
// text cut to at most max bytes, "..." marking a cut: what a message may quote of a user's text.
std::string cut_text(const std::string& text, size_t max);

// Strict number parsing: the whole text, finite; nullopt otherwise.
std::optional<double> parse_finite(const std::string& text);

// The name in `known` that `word` most likely misspells, for a "did you mean" hint: the closest
// by edit distance (case aside) if within one edit of a word of up to 4 letters, two of a longer
// one, or else the only name that `word` begins; "" when none is that close (a far-fetched guess
// misleads more than no guess).
std::string closest_name(const std::string& word, const std::vector<std::string>& known);
// " (did you mean 'NAME'?)" for closest_name's answer, "" when it has none.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& known);

} // namespace onlab
