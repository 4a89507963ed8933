// `onlab check` on shaders from strangers: each threat gets exit code 2 and one line,
// and a secret marker in the file it aims at appears nowhere: not in stdout, not in stderr, not
// in any file written. The bounds (size, depth, time, memory) hold, and the parent comes back.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;
using test::kIsolateBoundsMemory;

namespace {

const std::string kMarker = "XSECRETX_7f3a9c"; // stands in for a secret near the shader

const char* const kBrdf = "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                          "{\n    return rho * max(dot(n, l), 0.0) / 3.14159265;\n}\n";

double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A secret beside the shaders' folder, and the outputs a check would write.
struct Tree {
    test::TempDir dir;
    fs::path shaders, json, markdown, image;
    explicit Tree(const std::string& name)
        : dir(name), shaders(dir / "shaders"), json(dir / "out" / "r.json"),
          markdown(dir / "out" / "r.md"), image(dir / "out" / "r.png")
    {
        test::write_file(dir / "secret.txt", kMarker + " = 1;\n" + kMarker + "_line2\n");
        fs::create_directories(shaders);
        fs::create_directories(dir / "out");
    }
    fs::path shader(const std::string& name, const std::string& lines) const
    {
        test::write_file(shaders / name, "#version 330 core\n" + lines + kBrdf);
        return shaders / name;
    }
    // onlab check SHADER with every output asked for, and `extra` options.
    test::RunResult check(const fs::path& shader, std::vector<std::string> extra = {},
                          const std::vector<std::string>& env = {}) const
    {
        std::vector<std::string> args = {"check",           shader.string(), "--no-cost",
                                         "--json",          json.string(),   "--markdown",
                                         markdown.string(), "--image",       image.string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return test::run_onlab(args, "", env);
    }
};

// Exit 2, one line naming `names`, the marker nowhere, no output file.
void check_refused(const Tree& t, const test::RunResult& r, const std::string& names)
{
    INFO("stderr: " << r.err.substr(0, 400));
    CHECK(r.exit_code == 2);
    CHECK(test::lines_of(r.err).size() == 1);
    CHECK(r.err.find(names) != std::string::npos);
    CHECK(r.out.find(kMarker) == std::string::npos);
    CHECK(r.err.find(kMarker) == std::string::npos);
    for (const fs::path& out : {t.json, t.markdown, t.image})
        CHECK_MESSAGE(!fs::exists(out), out.string());
    for (const auto& entry : fs::recursive_directory_iterator(t.dir / "out"))
        if (entry.is_regular_file())
            CHECK(test::read_file(entry.path()).find(kMarker) == std::string::npos);
}

} // namespace

TEST_SUITE("untrusted shaders")
{
    TEST_CASE("an include of a file outside the folder is refused, naming the include")
    {
        const Tree t("untrusted_outside");
        check_refused(t, t.check(t.shader("up.glsl", "#include \"../secret.txt\"\n")),
                      "up.glsl:2: #include \"../secret.txt\" refused: it climbs out");
    }

    TEST_CASE("an absolute include is refused, /proc/self/environ included")
    {
        const Tree t("untrusted_absolute");
        const std::string secret = (t.dir / "secret.txt").string();
        check_refused(t, t.check(t.shader("abs.glsl", "#include \"" + secret + "\"\n")),
                      "refused: an absolute path");
        check_refused(t,
                      t.check(t.shader("env.glsl", "#include \"/proc/self/environ\"\n"), {},
                              {"ONLAB_TEST_SECRET=" + kMarker}),
                      "refused: an absolute path");
    }

    TEST_CASE("a symbolic link that points out of the folder is refused")
    {
        const Tree t("untrusted_link");
        fs::create_symlink("../secret.txt", t.shaders / "lib.glsl");
        check_refused(t, t.check(t.shader("link.glsl", "#include \"lib.glsl\"\n")),
                      "#include \"lib.glsl\" refused: it resolves outside the shader's folder");
    }

    TEST_CASE("a symbolic link inside the folder to a hidden file is refused, never quoted")
    {
        const Tree t("untrusted_hidden_link");
        test::write_file(t.shaders / ".git" / "config", kMarker + " = 1;\n");
        fs::create_symlink(".git/config", t.shaders / "cfg.glsl");
        check_refused(t, t.check(t.shader("cfg_user.glsl", "#include \"cfg.glsl\"\n")),
                      "#include \"cfg.glsl\" refused: a hidden file or folder (.git)");
        check_refused(t, t.check(t.shaders / "cfg.glsl"), "a hidden file or folder (.git)");
    }

    TEST_CASE("the file given, a symbolic link out of its folder, is refused too")
    {
        const Tree t("untrusted_given_link");
        fs::create_symlink("../secret.txt", t.shaders / "given.glsl");
        check_refused(t, t.check(t.shaders / "given.glsl"),
                      "a symbolic link to a file outside its folder, refused");
    }

    TEST_CASE("/dev/zero, named or through a link, is refused without reading it")
    {
        const Tree t("untrusted_zero");
        const auto start = std::chrono::steady_clock::now();
        check_refused(t, t.check(t.shader("zero.glsl", "#include \"/dev/zero\"\n")),
                      "#include \"/dev/zero\" refused");
        fs::create_symlink("/dev/zero", t.shaders / "zero_link.glsl");
        check_refused(t, t.check(t.shader("zero2.glsl", "#include \"zero_link.glsl\"\n")),
                      "#include \"zero_link.glsl\" refused");
        check_refused(t, t.check("/dev/zero"), "/dev/zero");
        CHECK(seconds_since(start) < 60); // generous: reading /dev/zero would never end
    }

    TEST_CASE("a 100 MB source is refused at the source-size bound, and the bound has an option")
    {
        const Tree t("untrusted_huge");
        {
            std::ofstream out(t.shaders / "huge.glsl", std::ios::binary);
            out << "#version 330 core\n" << kBrdf;
            const std::string line = "// " + kMarker + std::string(1000, 'x') + "\n";
            for (int i = 0; i < 100 * 1024; ++i)
                out << line;
        }
        const auto start = std::chrono::steady_clock::now();
        check_refused(t, t.check(t.shaders / "huge.glsl"), "(the source-size limit)");
        CHECK(seconds_since(start) < 60);
        check_refused(t, t.check(t.shaders / "huge.glsl", {"--max-source-size", "2K"}),
                      "over 2048 bytes");
        fs::remove(t.shaders / "huge.glsl"); // 100 MB: not left for the TempDir to find
    }

    TEST_CASE("a 10 000-level include chain stops at the include depth, which has an option")
    {
        const Tree t("untrusted_chain");
        for (int i = 0; i < 10000; ++i)
            test::write_file(t.shaders / ("c" + std::to_string(i) + ".glsl"),
                             "#include \"c" + std::to_string(i + 1) + ".glsl\"\n");
        test::write_file(t.shaders / "c10000.glsl", "#include \"../secret.txt\"\n");
        const fs::path chain = t.shader("chain.glsl", "#include \"c0.glsl\"\n");
        check_refused(t, t.check(chain), "nested deeper than 16 (the include-depth limit)");
        check_refused(t, t.check(chain, {"--max-include-depth", "3"}), "nested deeper than 3");
    }

    TEST_CASE("a shader that never finishes is stopped in bounded time, by the eval or whole limit")
    {
        const Tree t("untrusted_loop");
        // float x + 1 stops growing at 2^24: the condition never fails, and no compiler can
        // drop the loop without knowing that. llvmpipe ends every loop after 65 535 iterations,
        // so a point does finish; a batch then takes seconds, and the whole check far over 20 s
        // (some 10^7 points at 65 535 iterations each): one of the two deadlines must stop it.
        test::write_file(t.shaders / "loop.glsl",
                         "#version 330 core\n"
                         "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n{\n"
                         "    float x = sigma + 1.0;\n    while (x > 0.0)\n        x += 1.0;\n"
                         "    return rho * x;\n}\n");
        const auto start = std::chrono::steady_clock::now();
        const test::RunResult r =
            t.check(t.shaders / "loop.glsl", {"--eval-timeout", "2", "--timeout", "20"});
        const double seconds = seconds_since(start);
        check_refused(t, r, "loop.glsl");
        const bool eval = r.err.find("over 2 s (--eval-timeout)") != std::string::npos;
        const bool whole = r.err.find("after 20 s (--timeout)") != std::string::npos;
        CHECK((eval || whole));
        MESSAGE("the endless loop was stopped after "
                << seconds << " s by " << std::string(eval ? "--eval-timeout" : "--timeout"));
        CHECK(seconds < 240); // generous: the point is that it ends
    }

    TEST_CASE("a shader that unrolls a huge loop hits the memory or compile-time bound")
    {
        if (!kIsolateBoundsMemory) {
            MESSAGE("skipped: the sanitizer's shadow memory is over any RLIMIT_AS (isolate.h), so "
                    "this would take the machine's memory instead");
            return;
        }
        const Tree t("untrusted_unroll");
        // The preprocessor writes out 2^24 statements: a loop unrolled by hand, as a shader
        // generator would, too large for any driver to compile in memory or in time. 2 GiB: room
        // for what onlab's libraries and llvmpipe's threads map before any shader, so that only
        // the shader runs out (a lambert check must still fit under the limit).
        std::string lines = "#define S0 x = x * 0.999 + sigma;\n";
        for (int i = 1; i <= 24; ++i)
            lines += "#define S" + std::to_string(i) + " S" + std::to_string(i - 1) + " S" +
                     std::to_string(i - 1) + "\n";
        test::write_file(t.shaders / "unroll.glsl",
                         "#version 330 core\n" + lines +
                             "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n{\n"
                             "    float x = 0.0;\n    S24\n    return rho * x;\n}\n");
        const auto start = std::chrono::steady_clock::now();
        const test::RunResult r =
            t.check(t.shaders / "unroll.glsl",
                    {"--memory-limit", "2G", "--compile-timeout", "30", "--timeout", "90"});
        const double seconds = seconds_since(start);
        check_refused(t, r, "check");
        const bool memory =
            r.err.find("ran out of memory (limit 2048 MiB, --memory-limit)") != std::string::npos;
        const bool time = r.err.find("(--compile-timeout)") != std::string::npos ||
                          r.err.find("(--timeout)") != std::string::npos;
        CHECK((memory || time));
        // Not the limit alone: the same bounds let a plain shader through.
        const test::RunResult plain =
            t.check(t.shader("plain.glsl", ""), {"--memory-limit", "2G", "--timeout", "300"});
        CHECK_MESSAGE(plain.exit_code == 0, plain.err);
        MESSAGE("the unrolled loop was stopped after " << seconds << " s: " << r.err);
        CHECK(seconds < 300); // generous: the point is that the parent comes back
    }

    // std::regex recurses once per character: a line of some 30 000 characters once crashed
    // onlab (SIGSEGV, exit 139) in the loader, before any fork, and in translate_log over a driver
    // message quoting a long identifier. Both now bound what a regex sees.
    TEST_CASE("a long comment line or a long identifier is one line and exit 2, not a crash")
    {
        const Tree t("untrusted_long_line");
        const test::RunResult comment =
            t.check(t.shader("comment.glsl", "// " + std::string(50000, 'x') + "\n"));
        INFO("stderr: " << comment.err.substr(0, 300));
        CHECK((comment.exit_code == 0 || comment.exit_code == 2));
        CHECK(test::lines_of(comment.err).size() <= 1);
        if (comment.exit_code == 2)
            CHECK(comment.err.find("comment.glsl") != std::string::npos);
        test::write_file(
            t.shaders / "ident.glsl",
            "#version 330 core\nvec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
            "{\n    return rho * " +
                std::string(200000, 'a') + ";\n}\n");
        const test::RunResult ident = test::run_onlab(
            {"eval", "--backend", "gl", "--models", "file:" + (t.shaders / "ident.glsl").string()},
            "theta_i,theta_r,phi,sigma,rho\n0.5,0.3,0.2,0.1,0.8\n");
        CHECK(ident.exit_code == 2);
        CHECK(test::lines_of(ident.err).size() == 1);
    }
}
