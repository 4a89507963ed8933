// glsl/ loading: #include expansion, #line mapping, and compile errors named by file and line.
#include <doctest/doctest.h>

#include <fstream>

#include "base/errors.h"
#include "gl/gl.h"
#include "gl/shader_source.h"
#include "platform/headless.h"
#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;

namespace {

void copy_glsl(const fs::path& to) { fs::copy(test::glsl_dir(), to, fs::copy_options::recursive); }

} // namespace

TEST_SUITE("shader_source")
{
    TEST_CASE("includes expand in place with #line, defines go right after #version")
    {
        const test::TempDir dir("glsl_expand");
        test::write_file(
            dir / "top.frag",
            "#version 330 core\n// a comment\n#include \"lib/a.glsl\"\nvoid main() {}\n");
        test::write_file(dir / "lib/a.glsl", "float a() { return 1.0; }\n#include \"b.glsl\"\n");
        test::write_file(dir / "lib/b.glsl", "float b() { return 2.0; }\n");
        const ShaderLibrary library(dir.path());
        const ExpandedSource s = library.load("top.frag", {"ONLAB_TEST 1"});
        CHECK(s.text == "#version 330 core\n#define ONLAB_TEST 1\n#line 2 0\n// a comment\n"
                        "#line 100001 1\nfloat a() { return 1.0; }\n"
                        "#line 200001 2\nfloat b() { return 2.0; }\n#line 100003 1\n"
                        "#line 4 0\nvoid main() {}\n");
        CHECK(s.files == std::vector<std::string>{"top.frag", "lib/a.glsl", "lib/b.glsl"});
    }

    TEST_CASE("an overlay's file replaces the root's at the same path, the others stay the root's")
    {
        const test::TempDir dir("glsl_overlay");
        test::write_file(dir / "root/top.frag",
                         "#version 330 core\n#include \"lib/a.glsl\"\n#include \"lib/b.glsl\"\n");
        test::write_file(dir / "root/lib/a.glsl", "float a() { return 1.0; }\n");
        test::write_file(dir / "root/lib/b.glsl", "float b() { return 2.0; }\n");
        test::write_file(dir / "variant/lib/a.glsl", "float a() { return 3.0; }\n");
        const ExpandedSource s = ShaderLibrary(dir / "root", dir / "variant").load("top.frag");
        CHECK(s.text.find("return 3.0") != std::string::npos);
        CHECK(s.text.find("return 1.0") == std::string::npos);
        CHECK(s.text.find("return 2.0") != std::string::npos);
        CHECK(ShaderLibrary(dir / "root").load("top.frag").text.find("return 1.0") !=
              std::string::npos);
        CHECK(ShaderLibrary(dir / "root", dir / "variant").path_of("lib/b.glsl") ==
              dir / "root/lib/b.glsl");
        CHECK_THROWS_WITH_AS(
            ShaderLibrary(dir / "root", dir / "none"),
            ("shader overlay directory '" + (dir / "none").string() + "' does not exist").c_str(),
            UsageError);
    }

    TEST_CASE(
        "an #include inside a comment is left alone, and a second #include of a file is skipped")
    {
        const test::TempDir dir("glsl_comments");
        test::write_file(
            dir / "top.frag",
            "#version 330 core\n/* #include \"missing.glsl\"\n#include \"missing.glsl\"\n*/\n"
            "// #include \"missing.glsl\"\n#include \"a.glsl\"\n#include \"a.glsl\"\n");
        test::write_file(dir / "a.glsl", "float a;\n");
        const ExpandedSource s = ShaderLibrary(dir.path()).load("top.frag");
        CHECK(s.files.size() == 2);
        CHECK(s.text.find("float a;") == s.text.rfind("float a;"));
    }

    TEST_CASE("a missing include and a cycle name the file and line")
    {
        const test::TempDir dir("glsl_bad_include");
        test::write_file(dir / "missing.frag", "#version 330 core\n\n#include \"nope.glsl\"\n");
        const ShaderLibrary library(dir.path());
        CHECK_THROWS_WITH_AS(
            library.load("missing.frag"),
            doctest::Contains("glsl/missing.frag:3: cannot open #include \"nope.glsl\""),
            UsageError);
        // Include-once by path stops a plain cycle; a path that keeps growing (here through a
        // directory link to itself) is caught by the depth limit.
        test::write_file(dir / "deep.frag", "#version 330 core\n#include \"d/x.glsl\"\n");
        test::write_file(dir / "d/x.glsl", "#include \"d/x.glsl\"\n");
        fs::create_directory_symlink(".", dir / "d/d");
        CHECK_THROWS_WITH_AS(library.load("deep.frag"), doctest::Contains("nested deeper than 16"),
                             UsageError);
        CHECK_THROWS_AS(ShaderLibrary(dir / "no-such-dir"), UsageError);
        test::write_file(dir / "cond.frag",
                         "#version 330 core\n#ifdef X\n#include \"a.glsl\"\n#endif\n");
        test::write_file(dir / "a.glsl", "float a;\n");
        CHECK_THROWS_WITH_AS(library.load("cond.frag"),
                             doctest::Contains("glsl/cond.frag:3: #include inside #if"),
                             UsageError);
    }

    TEST_CASE("a missing or empty top file, one without #version, an include too long: refused")
    {
        const test::TempDir dir("glsl_refused");
        const ShaderLibrary library(dir.path());
        CHECK_THROWS_WITH_AS(library.load("none.frag"),
                             ("cannot read shader '" + (dir / "none.frag").string() + "'").c_str(),
                             UsageError);
        test::write_file(dir / "empty.frag", "");
        CHECK_THROWS_WITH_AS(library.load("empty.frag"), doctest::Contains("cannot read shader"),
                             UsageError);
        test::write_file(dir / "bare.frag", "// no version\n#version 330 core\n");
        CHECK_THROWS_WITH_AS(library.load("bare.frag"),
                             "glsl/bare.frag:1: the first line must be #version", UsageError);
        // Line numbers are id * kLineStride + line: a file of kLineStride lines would run into
        // the next file's numbers.
        test::write_file(dir / "long.glsl", std::string(kLineStride, '\n'));
        test::write_file(dir / "fits.glsl", std::string(kLineStride - 1, '\n'));
        test::write_file(dir / "top.frag", "#version 330 core\n#include \"long.glsl\"\n");
        CHECK_THROWS_WITH_AS(
            library.load("top.frag"),
            ("glsl/long.glsl: longer than " + std::to_string(kLineStride - 1) + " lines").c_str(),
            UsageError);
        test::write_file(dir / "top.frag", "#version 330 core\n#include \"fits.glsl\"\n");
        CHECK(library.load("top.frag").lines.at(1).size() == kLineStride - 1);
    }

    TEST_CASE("driver log lines that name no known file:line are kept, in a user program the first")
    {
        ExpandedSource s;
        s.files = {"top.frag"};
        s.lines = {{"#version 330 core", "float x = y;"}};
        s.from_user = {false};
        // A line of no pattern, a mapped one, one naming a source string that is none of ours.
        CHECK(s.translate_log("warning: a note\n0:2(11): error: `y' undeclared\n\n"
                              "9:4(1): error: elsewhere\n") ==
              "warning: a note\nglsl/top.frag:2: error: `y' undeclared\n    float x = y;\n"
              "9:4(1): error: elsewhere");
        CHECK(s.translate_log("just words\n") == "just words");

        s.files.push_back("u.glsl");
        s.lines.push_back({"vec3 a;", "vec3 b;"});
        s.from_user.push_back(true);
        // One line: the first unmapped line only, cut and made printable.
        CHECK(s.translate_log("first \x01 note\nsecond note\n9:4(1): error: elsewhere\n") ==
              "first \\u0001 note");
        CHECK(s.translate_log(std::string(400, 'x') + "\n") == std::string(320, 'x') + "...");
        // A line that maps wins over the unmapped ones before it.
        CHECK(s.translate_log("a note\n1:100002(3): error: z\n") ==
              "u.glsl:2: error: z (in: vec3 b;)");
    }

    TEST_CASE("a compile error in an included file is reported as glsl/<file>:<line> with the line")
    {
        const test::TempDir dir("glsl_broken");
        copy_glsl(dir / "glsl");
        const fs::path brdf = dir / "glsl/brdf/oren_nayar.glsl";
        std::vector<std::string> lines = test::lines_of(test::read_file(brdf));
        // Break a statement inside a function of the included file. (Mesa reports an error in a
        // global initializer at the next global declaration of the top file instead.)
        size_t target = 0; // 1-based line of the inserted statement
        for (size_t i = 0; i < lines.size() && target == 0; ++i)
            if (lines[i].find("float s2 = min(sigma * sigma") != std::string::npos)
                target = i + 2;
        REQUIRE(target > 1);
        lines.insert(lines.begin() + (target - 1), "    float broken = undeclared_thing;");
        std::string text;
        for (const auto& l : lines)
            text += l + "\n";
        test::write_file(brdf, text);

        platform::HeadlessContext context;
        const ShaderLibrary library(dir / "glsl");
        try {
            gl::Program program(library, "sphere.vert", "sphere.frag");
            FAIL("a broken shader compiled");
        } catch (const UsageError& e) {
            const std::string message = e.what();
            MESSAGE(message);
            CHECK(message.rfind("glsl/brdf/oren_nayar.glsl:" + std::to_string(target) + ": ", 0) ==
                  0);
            CHECK(message.find("undeclared_thing") != std::string::npos);
            CHECK(message.find("    float broken = undeclared_thing;") != std::string::npos);
        }
    }

    TEST_CASE("the shipped shaders compile and link")
    {
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        CHECK_NOTHROW(gl::Program(library, "sphere.vert", "sphere.frag"));
        CHECK_NOTHROW(gl::Program(library, "fullscreen.vert", "eval.frag"));
    }
}
