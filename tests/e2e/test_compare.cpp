// `onlab compare` as a user meets it: one Markdown row per model, in the order asked, a model
// against itself without error in double, and the GLSL within float rounding of its double.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "support.h"

using namespace onlab;

namespace {

// A table row's cells: model, max, at, RMS, max away, RMS away, non-finite.
std::vector<std::string> cells(const std::string& row)
{
    std::vector<std::string> out;
    size_t start = 1; // after the leading '|'
    while (true) {
        const size_t bar = row.find('|', start);
        if (bar == std::string::npos)
            return out;
        std::string cell = row.substr(start, bar - start);
        cell.erase(0, cell.find_first_not_of(' '));
        cell.erase(cell.find_last_not_of(' ') + 1);
        out.push_back(cell);
        start = bar + 1;
    }
}

struct Row {
    std::string model;
    double max, rms, max_away, rms_away;
    std::string non_finite;
};

// The rows of compare's table; REQUIREs its header lines.
std::vector<Row> table(const std::string& out, const std::string& reference,
                       const std::string& backend)
{
    const std::vector<std::string> lines = test::lines_of(out);
    REQUIRE(lines.size() >= 4);
    CHECK(lines[0].rfind("Error against `" + reference + "` (C++ double) of each model (" +
                             backend + " backend), in pi Lr/(rho E0)",
                         0) == 0);
    CHECK(lines[1].empty());
    CHECK(lines[2] ==
          "| model | max | at (theta_i, theta_r, phi deg; sigma) | RMS | max away | RMS away "
          "| non-finite |");
    CHECK(lines[3] == "|---|---|---|---|---|---|---|");
    std::vector<Row> rows;
    for (size_t k = 4; k < lines.size(); ++k) {
        const std::vector<std::string> c = cells(lines[k]);
        REQUIRE(c.size() == 7);
        rows.push_back(
            {c[0], std::stod(c[1]), std::stod(c[3]), std::stod(c[4]), std::stod(c[5]), c[6]});
    }
    return rows;
}

} // namespace

TEST_SUITE("compare")
{
    TEST_CASE("compare: a row per model in the order asked, and itself in double is no error")
    {
        const test::RunResult r = test::run_onlab(
            {"compare", "--models", "lambert,eon,on-full", "--reference", "on-full"});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const std::vector<Row> rows = table(r.out, "on-full", "cpu");
        REQUIRE(rows.size() == 3);
        CHECK(rows[0].model == "lambert");
        CHECK(rows[1].model == "eon");
        CHECK(rows[2].model == "on-full");
        CHECK(rows[2].max == 0);
        CHECK(rows[2].rms == 0);
        CHECK(rows[2].max_away == 0);
        CHECK(rows[2].rms_away == 0);
        CHECK(rows[0].max > 0); // on-full leaves Lambert for sigma > 0
        for (const Row& row : rows) {
            CAPTURE(row.model);
            // Away is a part of the grid; an RMS never exceeds its max.
            CHECK(row.max_away <= row.max);
            CHECK(row.rms <= row.max);
            CHECK(row.rms_away <= row.max_away);
            CHECK(row.non_finite == "0");
        }
    }

    TEST_CASE("compare --backend gl: on-full's GLSL within float rounding of its double")
    {
        const test::RunResult r = test::run_onlab({"compare", "--models", "on-full,lambert",
                                                   "--reference", "on-full", "--backend", "gl"});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const std::vector<Row> rows = table(r.out, "on-full", "gl");
        REQUIRE(rows.size() == 2);
        CHECK(rows[0].model == "on-full");
        CHECK(rows[0].max <= 1e-5); // the exact forms' bound: float inputs and atan/sqrt only
        CHECK(rows[1].model == "lambert");
        CHECK(rows[1].max > 0);
        CHECK(rows[0].non_finite == "0");
    }
}
