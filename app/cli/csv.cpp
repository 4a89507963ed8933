// Strict reading of eval's input CSV.
#include "cli/csv.h"

#include <array>
#include <cmath>

#include "base/errors.h"
#include "base/files.h"
#include "base/format.h"
#include "base/numbers.h"
#include "base/parse.h"

namespace onlab {

namespace {

const std::array<const char*, 5> names = {"theta_i", "theta_r", "phi", "sigma", "rho"};

// A field as a message shows it: a finite number may still be a long run of digits.
std::string shown(const std::string& field) { return field.substr(0, 40); }

// "; in degrees? 30 deg is 0.523598776 rad" for an angle that no angle in radians is (beyond
// pi, or 2 pi for phi) and a degree could be (a full turn at most); "" otherwise.
std::string degrees_hint(const std::string& field, double value, double beyond)
{
    if (std::abs(value) <= beyond || std::abs(value) > 360)
        return "";
    return "; in degrees? " + shown(field) + " deg is " + csv_number(value * kPi / 180) + " rad";
}

// Each value within its column's domain (csv.h), else the line, the column and the value.
void check_domain(const std::string& where, const std::array<std::string, 5>& fields,
                  const std::array<double, 5>& v, const ThetaDomain& theta)
{
    for (int c = 0; c < 2; ++c)
        if (v[c] < 0 || v[c] > theta.max)
            throw UsageError(where + names[c] + " " + shown(fields[c]) + " is outside " +
                             theta.text + " radians" + theta.why +
                             degrees_hint(fields[c], v[c], kPi));
    if (std::abs(v[2]) > kMaxPhi)
        throw UsageError(where + "phi " + shown(fields[2]) + " is outside [-2 pi, 2 pi] radians" +
                         degrees_hint(fields[2], v[2], kMaxPhi));
    if (v[3] < 0)
        throw UsageError(where + "sigma " + shown(fields[3]) + " is negative");
    if (v[3] > kMaxSigma)
        throw UsageError(where + "sigma " + shown(fields[3]) +
                         " is above 1e6 (onlab's largest sigma, in radians)");
    if (v[4] < 0 || v[4] > 1)
        throw UsageError(where + "rho " + shown(fields[4]) + " is outside [0, 1]");
}

} // namespace

std::vector<EvalRow> read_eval_csv(std::istream& in, const std::string& source,
                                   const ThetaDomain& theta)
{
    std::vector<EvalRow> rows;
    std::string line;
    size_t number = 0;
    bool have_header = false;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        const std::string where = source + " line " + std::to_string(number) + ": ";
        if (!have_header) {
            if (line != kEvalHeader)
                throw UsageError(where + "expected the header '" + kEvalHeader + "', got '" +
                                 printable(line.substr(0, 80)) + "'");
            have_header = true;
            continue;
        }
        if (line.empty())
            continue;
        std::array<double, 5> v{};
        std::array<std::string, 5> fields;
        size_t start = 0;
        for (size_t c = 0; c < names.size(); ++c) {
            const size_t comma = line.find(',', start);
            const bool last = c + 1 == names.size();
            if ((comma == std::string::npos) != last)
                throw UsageError(where + "expected 5 comma-separated values (" + kEvalHeader +
                                 "), got '" + printable(line.substr(0, 80)) + "'");
            const std::string& field = fields[c] = line.substr(start, comma - start);
            const std::optional<double> value = parse_finite(field);
            if (!value)
                throw UsageError(where + names[c] + " '" + printable(field.substr(0, 40)) +
                                 "' is not a finite number");
            v[c] = *value;
            start = comma + 1;
        }
        check_domain(where, fields, v, theta);
        rows.push_back({line, number, v[0], v[1], v[2], v[3], v[4]});
    }
    if (!have_header)
        throw UsageError(source + ": empty; expected the header '" + std::string(kEvalHeader) +
                         "'");
    return rows;
}

std::string csv_number(double x) { return format_text("%.9g", x); }

int write_stdout(const std::string& text)
{
    write_standard_output(text);
    return 0;
}

} // namespace onlab
