// Strict reading of eval's input CSV.
#include "cli/csv.h"

#include <array>
#include <cstdio>

#include "base/errors.h"
#include "base/parse.h"

namespace onlab {

std::vector<EvalRow> read_eval_csv(std::istream& in, const std::string& source)
{
    static const std::array<const char*, 5> names = {"theta_i", "theta_r", "phi", "sigma", "rho"};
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
            if (!parse_finite(field, v[c]))
                throw UsageError(where + names[c] + " '" + printable(field.substr(0, 40)) +
                                 "' is not a finite number");
            start = comma + 1;
        }
        if (v[3] < 0)
            throw UsageError(where + "sigma " + fields[3] + " is negative");
        if (v[4] < 0 || v[4] > 1)
            throw UsageError(where + "rho " + fields[4] + " is outside [0, 1]");
        rows.push_back({line, number, v[0], v[1], v[2], v[3], v[4]});
    }
    if (!have_header)
        throw UsageError(source + ": empty; expected the header '" + std::string(kEvalHeader) +
                         "'");
    return rows;
}

std::string csv_number(double x)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", x);
    return buf;
}

int write_stdout(const std::string& text)
{
    std::fwrite(text.data(), 1, text.size(), stdout);
    return std::fflush(stdout) == 0 ? 0 : 1;
}

} // namespace onlab
