// onlab bench --error-table (the table the error budget chooses from) checked against what the
// models must give by their physics; and the refusals that only an environment can provoke: a
// GL below 3.3 on either headless platform, an output that is a directory or in a directory the
// user cannot write.
#include <doctest/doctest.h>


#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;

namespace {

// Exit code 2 and exactly one line on stderr, which starts "onlab: " and contains `what`.
void check_one_line_refusal(const test::RunResult& r, const std::string& what)
{
    CAPTURE(r.err);
    CHECK(r.exit_code == 2);
    CHECK(test::lines_of(r.err).size() == 1);
    CHECK(r.err.rfind("onlab: ", 0) == 0);
    CHECK(r.err.find(what) != std::string::npos);
}

} // namespace

TEST_SUITE("error table and refusals")
{
    TEST_CASE("bench --error-table: on-full is the zero, every model is Lambert at sigma 0")
    {
        const test::TempDir dir("error_table");
        const fs::path file = dir / "t.json";
        const test::RunResult r =
            test::run_onlab({"bench", "--error-table", file.string(), "--frames", "1"});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const nlohmann::json t = nlohmann::json::parse(test::read_file(file));
        // The grid the budget reads: sigma 0 to 1.6 by 0.05, then 2, 3 and 10; light 0 to 180.
        const std::vector<double> sigmas = t["sigmas"], thetas = t["light_thetas"];
        REQUIRE(sigmas.size() == 36);
        CHECK(sigmas[20] == doctest::Approx(1.0));
        CHECK(sigmas.back() == 10);
        REQUIRE(thetas.size() == 19);
        CHECK(thetas[6] == 60);
        const size_t at_60 = 6, sigma_1 = 20;
        double last_cost = 0;
        bool saw_lambert = false, saw_on_full = false;
        for (const nlohmann::json& m : t["models"]) {
            const std::string name = m["name"];
            CAPTURE(name);
            const std::vector<double> error = m["error"];
            REQUIRE(error.size() == sigmas.size() * thetas.size());
            // Sorted by cost, cheapest first.
            CHECK(double(m["cost_ms"]) >= last_cost);
            last_cost = m["cost_ms"];
            // The paper's models are Lambert at sigma = 0: only float error is left there, at
            // every light angle. The chapter's ports are not (docs/chapter-errata.md).
            if (name.rfind("chapter", 0) != 0)
                for (size_t k = 0; k < thetas.size(); ++k)
                    CHECK(error[k] < 1e-5);
            CHECK(name != "eon"); // the table holds the models the budget may choose
            if (name == "on-full") {
                saw_on_full = true;
                for (double e : error)
                    CHECK(e == 0);
            }
            if (name == "lambert") {
                saw_lambert = true;
                // sigma = 1 at 60 deg: the rough sphere's backscatter, which Lambert lacks.
                CHECK(error[sigma_1 * thetas.size() + at_60] > 0.1);
            }
        }
        CHECK(saw_lambert);
        CHECK(saw_on_full);
    }

    TEST_CASE("a GL below 3.3 on either headless platform: one line naming the platform, exit 2")
    {
        const std::string csv = "theta_i,theta_r,phi,sigma,rho\n0.5,0.5,0,0.3,0.8\n";
        for (const char* platform : {"osmesa", "egl"}) {
            CAPTURE(platform);
            const test::RunResult r =
                test::run_onlab({"eval", "--backend", "gl", "--platform", platform}, csv,
                                {"MESA_GL_VERSION_OVERRIDE=3.0"});
            check_one_line_refusal(r, std::string(platform) == "egl"
                                          ? "EGL could not create an OpenGL 3.3 core context"
                                          : "OSMesa could not create an OpenGL 3.3 core context");
            CHECK(r.out.empty());
        }
    }

    TEST_CASE("an output that is a directory, or in a directory not writable, is refused first")
    {
        const test::TempDir dir("refused_outputs");
        fs::create_directories(dir / "shot.png");
        check_one_line_refusal(test::run_onlab({"render", "--out", (dir / "shot.png").string()}),
                               "cannot write '" + (dir / "shot.png").string() +
                                   "': it is a directory");
        // Not writable: as root every directory is, so run as nobody where setpriv is.
        const std::optional<std::string> prefix = test::unprivileged_prefix();
        if (!prefix) {
            MESSAGE("root without setpriv: the unwritable case is not run");
            return;
        }
        const fs::path locked = dir / "locked";
        fs::create_directories(locked);
        fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec |
                                    fs::perms::group_read | fs::perms::group_exec |
                                    fs::perms::others_read | fs::perms::others_exec);
        const std::string out = (locked / "x.png").string();
        const test::RunResult r = test::run_onlab_in(
            dir.path(), {"render", "--size", "64x64", "--out", out}, ONLAB_EXE, *prefix);
        check_one_line_refusal(r, "cannot write '" + out + "': directory '" + locked.string() +
                                      "' is not writable");
        CHECK_FALSE(fs::exists(out));
    }
}
