// libFuzzer target for eval's CSV reader: a documented UsageError is the answer to bad input;
// a crash, a sanitizer report, any other exception or a row breaking the format's rules is a bug.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "base/errors.h"
#include "cli/csv.h"
#include "oracle.h"

namespace {

[[noreturn]] void bug(const std::string& what) { onlab::test::bug("fuzz_csv", what); }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::istringstream in(text);
    std::vector<onlab::EvalRow> rows;
    try {
        rows = onlab::read_eval_csv(in, "<fuzz>");
    } catch (const onlab::UsageError& e) {
        // Documented: one line, naming where the input went wrong.
        onlab::test::check_message("fuzz_csv", e.what());
        return 0;
    }
    for (const onlab::EvalRow& r : rows) {
        for (const double v : {r.theta_i, r.theta_r, r.phi, r.sigma, r.rho})
            if (!std::isfinite(v))
                bug("accepted a non-finite value in '" + r.text + "'");
        if (r.sigma < 0)
            bug("accepted a negative sigma in '" + r.text + "'");
        if (r.rho < 0 || r.rho > 1)
            bug("accepted rho outside [0, 1] in '" + r.text + "'");
        if (r.text.empty() || r.text.find('\n') != std::string::npos)
            bug("a row's echoed text is empty or spans lines");
        // The echoed text is the row: read alone, it gives the same values.
        std::istringstream again(std::string(onlab::kEvalHeader) + "\n" + r.text + "\n");
        const std::vector<onlab::EvalRow> one = onlab::read_eval_csv(again, "<again>");
        if (one.size() != 1 || one[0].theta_i != r.theta_i || one[0].theta_r != r.theta_r ||
            one[0].phi != r.phi || one[0].sigma != r.sigma || one[0].rho != r.rho)
            bug("the row '" + r.text + "' reads differently on its own");
    }
    return 0;
}
