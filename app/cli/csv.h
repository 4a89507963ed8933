// The CSV that `onlab eval` reads: theta_i,theta_r,phi,sigma,rho (radians), one row per line.
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace onlab {

constexpr const char* kEvalHeader = "theta_i,theta_r,phi,sigma,rho";

struct EvalRow {
    std::string text; // the row as given (without line ending), echoed to the output
    size_t line;      // its line in the input, for messages
    double theta_i, theta_r, phi, sigma, rho;
};

// Throws UsageError naming the line, the column and the value of the first bad row.
std::vector<EvalRow> read_eval_csv(std::istream& in, const std::string& source_name);

// A number in the CSV onlab writes (eval, albedo, truth): 9 significant digits, which round-trip
// a float and are far below any model's error in double.
std::string csv_number(double x);

// Writes a whole, already formatted output to stdout; the exit code: 0, or 1 if it could not be
// written (a closed pipe, a full disk).
int write_stdout(const std::string& text);

} // namespace onlab
