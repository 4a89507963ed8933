// user/user_shader.h read as an attacker would write a shader: every include that leaves the
// folder of the file given, or names something that is not a plain file, is refused in one line
// that names the include and never quotes the target; the bounds hold without reading past them.
// Each load runs in a forked child (with a deadline), so that a crash or a hang in the loader
// fails its check instead of taking the test executable down or hanging it.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "base/errors.h"
#include "support.h"
#include "user/user_shader.h"

namespace fs = std::filesystem;
using namespace onlab;

namespace {

// What no refusal may quote: it stands in for a secret in the files around the shader.
const std::string kMarker = "XSECRETX_7f3a9c";

const char* const kBrdf = "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                          "{\n    return rho * max(dot(n, l), 0.0) / 3.14159265;\n}\n";

// The folder around the shader: a secret beside it, the shader's own folder below.
struct Tree {
    test::TempDir dir;
    fs::path shaders;
    explicit Tree(const std::string& name) : dir(name), shaders(dir / "shaders")
    {
        test::write_file(dir / "secret.txt", kMarker +
                                                 " = 1;\nvec3 user_brdf(vec3 n, vec3 l, vec3 v, "
                                                 "float sigma, vec3 rho) { return vec3(0); }\n");
        fs::create_directories(shaders);
    }
    // shaders/NAME: #version, the lines given, user_brdf.
    fs::path shader(const std::string& name, const std::string& lines) const
    {
        test::write_file(shaders / name, "#version 330 core\n" + lines + kBrdf);
        return shaders / name;
    }
};

// load_user_shader(path) in a child: "loaded", its UsageError's message, or how the child ended
// (a signal, or no answer in 20 s).
std::string load_outcome(const fs::path& path, const UserLimits& limits = {})
{
    return test::said_in_child([&]() -> std::string {
        try {
            load_user_shader(path.string(), limits);
            return "loaded";
        } catch (const UsageError& e) {
            return e.what();
        } catch (const std::exception& e) {
            return std::string("not a UsageError: ") + e.what();
        }
    });
}

// A refusal: one line, naming `names`, quoting nothing of the secret.
void check_refused(const std::string& said, const std::string& names)
{
    INFO("the loader said: " << said.substr(0, 300));
    CHECK(said != "loaded");
    CHECK(said.find('\n') == std::string::npos);
    CHECK(said.find(names) != std::string::npos);
    CHECK(said.find(kMarker) == std::string::npos);
    CHECK(said.rfind("crashed (signal", 0) != 0);
    CHECK(said.size() < 600);
}

} // namespace

TEST_SUITE("user shader confinement")
{
    TEST_CASE("includes that climb out, absolute ones and escaping links are refused")
    {
        const Tree t("confine_paths");
        check_refused(load_outcome(t.shader("up.glsl", "#include \"../secret.txt\"\n")),
                      "#include \"../secret.txt\" refused");
        check_refused(load_outcome(t.shader("deep_up.glsl", "#include \"a/../../secret.txt\"\n")),
                      "refused");
        const std::string absolute = (t.dir / "secret.txt").string();
        check_refused(load_outcome(t.shader("abs.glsl", "#include \"" + absolute + "\"\n")),
                      "refused: an absolute path");
        fs::create_symlink("../secret.txt", t.shaders / "lib.glsl");
        check_refused(load_outcome(t.shader("link.glsl", "#include \"lib.glsl\"\n")),
                      "#include \"lib.glsl\" refused");
        // A link to a folder outside, then ".." after it: resolved lexically inside the folder.
        fs::create_directories(t.dir / "outside" / "sub");
        fs::create_directory_symlink("../outside/sub", t.shaders / "out");
        check_refused(load_outcome(t.shader("dotdot.glsl", "#include \"out/../secret.txt\"\n")),
                      "refused");
        check_refused(load_outcome(t.shader("dotdot2.glsl", "#include \"out/../../secret.txt\"\n")),
                      "refused");
    }

    TEST_CASE("devices, /proc, FIFOs, folders and link loops are refused without a byte read")
    {
        const Tree t("confine_special");
        check_refused(load_outcome(t.shader("zero.glsl", "#include \"/dev/zero\"\n")),
                      "\"/dev/zero\" refused");
        fs::create_symlink("/dev/zero", t.shaders / "zero_link.glsl");
        check_refused(load_outcome(t.shader("zero2.glsl", "#include \"zero_link.glsl\"\n")),
                      "\"zero_link.glsl\" refused");
        check_refused(load_outcome(t.shader("env.glsl", "#include \"/proc/self/environ\"\n")),
                      "refused");
        fs::create_symlink("/proc/self/environ", t.shaders / "env_link.glsl");
        check_refused(load_outcome(t.shader("env2.glsl", "#include \"env_link.glsl\"\n")),
                      "refused");
        check_refused(load_outcome("/proc/self/environ"), "/proc/self/environ");
        check_refused(load_outcome("/dev/zero"), "/dev/zero");
        REQUIRE(mkfifo((t.shaders / "fifo.glsl").c_str(), 0600) == 0);
        check_refused(load_outcome(t.shader("fifo_inc.glsl", "#include \"fifo.glsl\"\n")),
                      "fifo.glsl");
        check_refused(load_outcome(t.shaders / "fifo.glsl"), "fifo.glsl");
        fs::create_directories(t.shaders / "dir.glsl");
        check_refused(load_outcome(t.shader("dir_inc.glsl", "#include \"dir.glsl\"\n")),
                      "dir.glsl");
        fs::create_symlink("loop_b.glsl", t.shaders / "loop_a.glsl");
        fs::create_symlink("loop_a.glsl", t.shaders / "loop_b.glsl");
        check_refused(load_outcome(t.shader("loop.glsl", "#include \"loop_a.glsl\"\n")),
                      "loop_a.glsl");
    }

    TEST_CASE("a file that includes itself is read once, a 10 000-level chain stops at the depth")
    {
        const Tree t("confine_chain");
        CHECK(load_outcome(t.shader("self.glsl", "#include \"self.glsl\"\n")) == "loaded");
        for (int i = 0; i < 10000; ++i)
            test::write_file(t.shaders / ("c" + std::to_string(i) + ".glsl"),
                             "#include \"c" + std::to_string(i + 1) + ".glsl\"\n");
        test::write_file(t.shaders / "c10000.glsl", kBrdf);
        const auto start = std::chrono::steady_clock::now();
        const std::string said = load_outcome(t.shader("chain.glsl", "#include \"c0.glsl\"\n"));
        check_refused(said, "nested deeper than 16 (the include-depth limit)");
        CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));
        UserLimits shallow;
        shallow.max_include_depth = 2;
        check_refused(load_outcome(t.shaders / "chain.glsl", shallow), "nested deeper than 2");
    }

    TEST_CASE("a 100 MB source is refused at the size bound without reading it all")
    {
        const Tree t("confine_size");
        {
            std::ofstream out(t.shaders / "huge.glsl", std::ios::binary);
            out << "#version 330 core\n" << kBrdf;
            const std::string line = "// " + std::string(1020, 'x') + "\n";
            for (int i = 0; i < 100 * 1024; ++i)
                out << line;
        }
        check_refused(load_outcome(t.shaders / "huge.glsl"), "(the source-size limit)");
        // The bound counts includes: two files of 600 kB each pass alone, not together.
        std::string half;
        for (int i = 0; i < 600; ++i)
            half += "// " + std::string(1020, 'x') + "\n";
        test::write_file(t.shaders / "half.glsl", half);
        test::write_file(t.shaders / "half2.glsl", half);
        check_refused(
            load_outcome(t.shader("two.glsl", "#include \"half.glsl\"\n#include \"half2.glsl\"\n")),
            "(the source-size limit)");
        fs::remove(t.shaders / "huge.glsl");
    }

    // libstdc++'s std::regex recurses once per character: a line of some 30 000 characters
    // overflowed the stack (SIGSEGV) in the loader's directive and @param matching, well under
    // the source bound. Directives are now matched by hand and regexes see only bounded lines.
    TEST_CASE("a very long line is refused in one line or loaded, never a crash")
    {
        const Tree t("confine_long_lines");
        const std::string many(200000, 'a');
        for (const auto& [name, line] :
             {std::pair<std::string, std::string>{"define.glsl", "#define X " + many + "\n"},
              {"include.glsl", "#include \"" + many + "\"\n"},
              {"spaces.glsl", std::string(200000, ' ') + "#define Y 1\n"},
              {"comment.glsl", "// " + many + "\n"}, // blanked to spaces, then matched
              {"param.glsl",
               "uniform float k; // @param(" + std::string(200000, '1') + ", 2, 1)\n"}}) {
            INFO(name);
            const std::string said = load_outcome(t.shader(name, line));
            // Loaded, or refused naming the file: not a crash, nor a sanitizer's report instead.
            CHECK((said == "loaded" || said.find(name + ":") != std::string::npos));
            CHECK(said.size() < 600);
        }
        test::write_file(t.shaders / "version.glsl",
                         "#version 330" + std::string(200000, ' ') + "\n" + kBrdf);
        const std::string said = load_outcome(t.shaders / "version.glsl");
        CHECK((said == "loaded" || said.find("version.glsl:1") != std::string::npos));
    }

    // The driver, given a C string, would stop at a NUL byte, and its error would name the wrong
    // line ("unexpected end of file" at line 1): the loader refuses it at its own line.
    TEST_CASE("a NUL byte is refused naming its line")
    {
        const Tree t("confine_nul");
        const std::string said =
            load_outcome(t.shader("nul.glsl", std::string("float a;\0\n", 10)));
        CHECK(said.find("nul.glsl:2") != std::string::npos);
    }

    // A shader's folder may be a repository's root: .git/config can hold a checkout token.
    TEST_CASE("hidden files and folders are refused as includes, their contents never shown")
    {
        const Tree t("confine_hidden");
        test::write_file(t.shaders / ".git" / "config", kMarker + "\n");
        test::write_file(t.shaders / ".env", kMarker + "\n");
        check_refused(load_outcome(t.shader("git.glsl", "#include \".git/config\"\n")),
                      "a hidden file or folder (.git)");
        check_refused(load_outcome(t.shader("env.glsl", "#include \"sub/../.env\"\n")),
                      "a hidden file or folder (.env)");
        test::write_file(t.shaders / "sub" / "part.glsl", "const float kPart = 1.0;\n");
        CHECK(load_outcome(t.shader("plain.glsl", "#include \"./sub/part.glsl\"\n")) == "loaded");
        // A link inside the folder is judged by where it leads, not by its own name.
        fs::create_symlink(".git/config", t.shaders / "cfg.glsl");
        check_refused(load_outcome(t.shader("link.glsl", "#include \"cfg.glsl\"\n")),
                      "a hidden file or folder (.git)");
        fs::create_symlink("sub/../.env", t.shaders / "sub" / "env.glsl");
        check_refused(load_outcome(t.shader("link2.glsl", "#include \"sub/env.glsl\"\n")),
                      "a hidden file or folder (.env)");
        check_refused(load_outcome(t.shaders / "cfg.glsl"), "a hidden file or folder (.git)");
    }

    TEST_CASE("a hard link is refused: its other name may be outside the folder")
    {
        const Tree t("confine_hard_link");
        fs::create_hard_link(t.dir / "secret.txt", t.shaders / "hard.glsl");
        check_refused(load_outcome(t.shader("uses.glsl", "#include \"hard.glsl\"\n")),
                      "#include \"hard.glsl\": a hard link, refused");
        check_refused(load_outcome(t.shaders / "hard.glsl"), "a hard link, refused");
        test::write_file(t.shaders / "single.glsl", "const float kSingle = 1.0;\n");
        CHECK(load_outcome(t.shader("ok.glsl", "#include \"single.glsl\"\n")) == "loaded");
    }
}
