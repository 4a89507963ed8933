// The CSV that `onlab eval` reads: theta_i,theta_r,phi,sigma,rho (radians), one row per line.
#pragma once

#include <cmath>
#include <istream>
#include <string>
#include <vector>

#include "base/numbers.h"

namespace onlab {

constexpr const char* kEvalHeader = "theta_i,theta_r,phi,sigma,rho";

struct EvalRow {
    std::string text; // the row as given (without line ending), echoed to the output
    size_t line;      // its line in the input, for messages
    double theta_i, theta_r, phi, sigma, rho;
};

// The polar angles' domain. eval takes any direction, [0, pi] (a model gives 0 below the horizon);
// truth's V-cavity surface needs light and viewer above it, [0, pi/2].
struct ThetaDomain {
    double max;
    const char* text; // "[0, pi]"
    const char* why;  // appended to the refusal: "" or " (light and viewer above the surface)"
};
constexpr ThetaDomain kEvalTheta{kPi, "[0, pi]", ""};
constexpr ThetaDomain kTruthTheta{kPi / 2, "[0, pi/2]", " (light and viewer above the surface)"};

// The domain of the other columns, the same for eval and truth: phi within [-2 pi, 2 pi] (both
// [0, 2 pi) and (-pi, pi] conventions, and a turn either way), sigma within [0, kMaxSigma]
// (base/parse.h: one limit everywhere), rho within [0, 1].
constexpr double kMaxPhi = 2 * kPi;

// Throws UsageError naming the line, the column and the value of the first bad row: a value that
// is no finite number, or outside its column's domain (an angle that looks like degrees, above
// the domain and at most 360, gets the value in radians as a hint).
std::vector<EvalRow> read_eval_csv(std::istream& in, const std::string& source_name,
                                   const ThetaDomain& theta = kEvalTheta);

// A number in the CSV onlab writes (eval, albedo, truth): 9 significant digits, which round-trip
// a float and are far below any model's error in double.
std::string csv_number(double x);

// Writes a whole, already formatted output to stdout and returns the exit code, 0; throws
// UsageError (exit 2, one line) if it could not be written (a full disk behind a redirection).
int write_stdout(const std::string& text);

} // namespace onlab
