// What the check end-to-end tests share: a check run with its JSON report, and a region of it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "support.h"

namespace onlab::test {

struct Checked {
    RunResult run;
    nlohmann::json report; // null where no JSON was written
};

// onlab check PATH --json, the timing left out (--no-cost: the figures then repeat exactly).
inline Checked check(const std::string& path, const std::vector<std::string>& more = {})
{
    TempDir dir("check");
    std::vector<std::string> args{"check", path, "--no-cost", "--json", (dir / "r.json").string()};
    args.insert(args.end(), more.begin(), more.end());
    Checked c{run_onlab(args), {}};
    if (std::filesystem::exists(dir / "r.json"))
        c.report = nlohmann::json::parse(read_file(dir / "r.json"));
    return c;
}

inline const nlohmann::json& region(const nlohmann::json& report, const std::string& name)
{
    for (const nlohmann::json& r : report["regions"])
        if (r["region"] == name)
            return r;
    FAIL("no region " << name);
    return report;
}

} // namespace onlab::test
