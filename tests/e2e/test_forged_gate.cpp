// `onlab check` as a gate on strangers' shaders (issue 32): the verdict cannot be forged by the
// user's text, the loader's work is linear in the file and inside --timeout, and a file's name
// reaches the log escaped, whatever bytes it holds. Each case failed on the tree before (f617b4d):
// the forged file passed against lambert, the megabyte of `a user_brdf(` ran far past every
// bound, and the names came out raw.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;

namespace {

// No byte of the text can start a line of its own or rewrite one on a terminal or a CI log page:
// no CR, LF, ESC, C1 control (UTF-8 C2 80..9F) or bidi override (E2 80 AE), and no line that
// begins a GitHub Actions command.
void check_escaped(const std::string& text)
{
    INFO("text: " << text.substr(0, 400));
    CHECK(test::lines_of(text).size() == 1);
    CHECK(text.find('\r') == std::string::npos);
    CHECK(text.find('\x1b') == std::string::npos);
    CHECK(text.find("\xc2\x9b") == std::string::npos);
    CHECK(text.find("\xe2\x80\xae") == std::string::npos);
    CHECK(text.find("\xff") == std::string::npos);
    for (const std::string& line : test::lines_of(text))
        CHECK(line.rfind("::", 0) != 0);
}

} // namespace

TEST_SUITE("check gate")
{
    TEST_CASE("check: the issue's macro behind a block comment no longer forges a pass")
    {
        const test::TempDir dir("gate_forged");
        test::write_file(
            dir / "main.glsl",
            "#version 330 core\n"
            "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho) { return vec3(-1.0); }\n"
            "#define /*\n"
            "*/ user_brdf(n, l, v, s, r) (vec3(0.3183098861837907) * r * max(l.z, 0.0))\n");
        const test::RunResult r = test::run_onlab(
            {"check", (dir / "main.glsl").string(), "--no-cost", "--against", "lambert"});
        INFO("stderr: " << r.err);
        CHECK(r.exit_code == 1); // its values are its function's own: -1 everywhere
        CHECK(r.err.find("fails against lambert") != std::string::npos);
        CHECK(r.out.find("verdict against lambert: pass") == std::string::npos);
    }

    TEST_CASE("check: a megabyte of `a user_brdf(` is refused in linear time, within --timeout")
    {
        const test::TempDir dir("gate_linear");
        std::string text = "#version 330 core\n";
        while (text.size() + 13 <= (size_t(1) << 20))
            text += "a user_brdf(\n";
        test::write_file(dir / "slow.glsl", text);
        // The outer bound leaves the linear scan a wide margin, a sanitizer build's included; the
        // quadratic scan before it ran far past it, outside --timeout too.
        const test::RunResult r =
            test::run_onlab_in(dir.path(), {"check", "slow.glsl", "--no-cost", "--timeout", "50"},
                               ONLAB_EXE, "timeout 60 ");
        INFO("stderr: " << r.err);
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("slow.glsl: no user_brdf") != std::string::npos);
    }

    TEST_CASE("check: an include's name with CR, ESC, C1, bidi, bad UTF-8 or ::error is escaped")
    {
        const test::TempDir dir("gate_names");
        const std::string name = "x\r::error title=forged::\x1b[31m\xc2\x9b\xe2\x80\xae\xff.glsl";
        // A compile error in the included file: the driver's message names it.
        test::write_file(dir / name, "float broken = ;\n");
        test::write_file(dir / "top.glsl",
                         "#version 330 core\n#include \"" + name +
                             "\"\nvec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                             "{\n    return rho;\n}\n");
        const test::RunResult compile =
            test::run_onlab({"check", (dir / "top.glsl").string(), "--no-cost"});
        CHECK(compile.exit_code == 2);
        CHECK(compile.err.find("\\r::error title=forged::\\u001b[31m\\u009b\\u202e\\xff.glsl") !=
              std::string::npos);
        check_escaped(compile.err);
        // A refusal (no such file) names the include as written, escaped too.
        fs::remove(dir / name);
        const test::RunResult refused =
            test::run_onlab({"check", (dir / "top.glsl").string(), "--no-cost"});
        CHECK(refused.exit_code == 2);
        CHECK(refused.err.find("refused: no such file") != std::string::npos);
        check_escaped(refused.err);
        // The file given, named so too: its compile error, and a report that names it (a
        // newline in it once began a fake "verdict ... pass" line and a log command on stdout;
        // a byte not UTF-8 made the JSON's writer throw).
        const std::string fake = "y\n- verdict against lambert: pass\n::error::pwned\xff.glsl";
        test::write_file(dir / fake, "#version 330 core\nvec3 user_brdf(vec3 n, vec3 l, vec3 v, "
                                     "float sigma, vec3 rho) { return vec3(-1.0); }\n");
        const test::RunResult report = test::run_onlab(
            {"check", (dir / fake).string(), "--no-cost", "--against", "lambert", "--json", "-"});
        CHECK(report.exit_code == 1);
        check_escaped(report.err);
        CHECK(report.out.find("\n- verdict against lambert: pass") == std::string::npos);
        CHECK(report.out.find("\n::") == std::string::npos);
        // printable's escapes, as JSON writes a backslash: "\\n" in the file.
        CHECK(
            report.out.find(R"(y\\n- verdict against lambert: pass\\n::error::pwned\\xff.glsl)") !=
            std::string::npos);
        test::write_file(dir / name, "#version 330 core\nfloat broken = ;\n");
        const test::RunResult given =
            test::run_onlab({"check", (dir / name).string(), "--no-cost"});
        CHECK(given.exit_code == 2);
        check_escaped(given.err);
    }
}
