// A user's shader file (user/user_shader.h): its includes confined to its folder, every read
// bounded, the checks made before a driver sees it (compile errors: test_user_program.cpp).
#include <doctest/doctest.h>

#include <fstream>
#include <sys/stat.h>

#include "base/errors.h"
#include "gl/gl.h"
#include "platform/headless.h"
#include "support.h"
#include "usage_error.h"
#include "user/user_shader.h"

using namespace onlab;
namespace fs = std::filesystem;

namespace {

const std::string kBrdf = "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                          "{\n    return rho / 3.14159265 * max(dot(n, l), 0.0);\n}\n";

// A secret beside the shader's folder: no message may ever show it.
const std::string kSecret = "SECRET-6f1c2a";

// The refusal of loading `file`: one line, never the secret.
std::string refusal(const fs::path& file, const UserLimits& limits = {})
{
    const std::string m = test::usage_error([&] { load_user_shader(file.string(), limits); });
    CAPTURE(m);
    CHECK(m.find('\n') == std::string::npos);
    CHECK(m.find(kSecret) == std::string::npos);
    CHECK(m.size() < 600);
    return m;
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

TEST_SUITE("user shader")
{
    TEST_CASE("a user file expands with its includes: #version dropped, lines and names kept")
    {
        const test::TempDir dir("user_expand");
        test::write_file(dir / "m/main.glsl",
                         "#version 330 core\n#include \"lib/a.glsl\"\n" + kBrdf);
        test::write_file(dir / "m/lib/a.glsl",
                         "// a\n#include \"b.glsl\"\nfloat a() { return 1.0; }\n");
        test::write_file(dir / "m/lib/b.glsl", "float b() { return 2.0; }\n");
        const std::string path = (dir / "m/main.glsl").string();
        const UserShader s = load_user_shader(path);
        CHECK(s.path == path);
        // Includes are named beside PATH as given, relative to the file that includes them.
        CHECK(s.source.files == std::vector<std::string>{path, (dir / "m/lib/a.glsl").string(),
                                                         (dir / "m/lib/b.glsl").string()});
        CHECK(s.source.text.rfind("#line 1 0\n\n#line 100001 1\n// a\n#line 200001 2\n", 0) == 0);
        CHECK(contains(s.source.text, "#line 100003 1\nfloat a()"));
        CHECK(contains(s.source.text, "#line 3 0\nvec3 user_brdf("));
        CHECK(!contains(s.source.text, "#version"));
        CHECK(s.params.empty());
    }

    TEST_CASE("includes stay in the file's folder: absolute, .., a symbolic link out, a device")
    {
        const test::TempDir dir("user_confined");
        test::write_file(dir / "secret.txt", kSecret + "\n");
        test::write_file(dir / "m/sub/x.glsl", "float x() { return 1.0; }\n");
        const auto refused_include = [&](const std::string& target) {
            test::write_file(dir / "m/t.glsl", "// t\n#include \"" + target + "\"\n" + kBrdf);
            const std::string m = refusal(dir / "m/t.glsl");
            // The include as written, and where.
            CHECK(contains(m, (dir / "m/t.glsl").string() + ":2: #include \"" + target + "\""));
            return m;
        };
        CHECK(contains(refused_include((dir / "secret.txt").string()), "absolute path"));
        CHECK(contains(refused_include("/etc/passwd"), "absolute path"));
        CHECK(contains(refused_include("../secret.txt"), "climbs out"));
        CHECK(contains(refused_include("sub/../../secret.txt"), "climbs out"));
        CHECK(contains(refused_include("onlab:brdf"), "not available"));
        fs::create_symlink(dir / "secret.txt", dir / "m/link.glsl");
        CHECK(contains(refused_include("link.glsl"), "outside the shader's folder"));
        fs::create_directory_symlink(dir.path(), dir / "m/up");
        CHECK(contains(refused_include("up/secret.txt"), "outside the shader's folder"));
        fs::create_symlink("/dev/zero", dir / "m/zero.glsl");
        CHECK(contains(refused_include("zero.glsl"), "outside the shader's folder"));
        CHECK(contains(refused_include("missing.glsl"), "no such file"));
        // A dangling link out says it points out, not whether its target exists.
        fs::create_symlink(dir / "no-such-secret", dir / "m/dangling.glsl");
        CHECK(contains(refused_include("dangling.glsl"), "outside the shader's folder"));
        REQUIRE(mkfifo((dir / "m/fifo.glsl").c_str(), 0600) == 0);
        CHECK(contains(refused_include("fifo.glsl"), "not a regular file"));
        fs::create_directory(dir / "m/folder.glsl");
        CHECK(contains(refused_include("folder.glsl"), "not a regular file"));
        // A link that stays inside is followed.
        fs::create_symlink(dir / "m/sub/x.glsl", dir / "m/inside.glsl");
        test::write_file(dir / "m/ok.glsl",
                         "#include \"inside.glsl\"\n#include \"sub/x.glsl\"\n" + kBrdf);
        CHECK(load_user_shader((dir / "m/ok.glsl").string()).source.files.size() == 2);
    }

    TEST_CASE(
        "the file given: missing, a device, a FIFO, /proc, a link out are refused in one line")
    {
        const test::TempDir dir("user_given");
        CHECK(contains(refusal(dir / "none.glsl"), "none.glsl: cannot open"));
        CHECK(contains(refusal("/dev/zero"), "/dev/zero: not a regular file"));
        CHECK(contains(refusal("/proc/self/environ"), "/proc or /sys"));
        REQUIRE(mkfifo((dir / "f.glsl").c_str(), 0600) == 0);
        CHECK(contains(refusal(dir / "f.glsl"), "not a regular file"));
        CHECK(contains(test::usage_error([] { load_user_shader(""); }), "needs a path"));
        test::write_file(dir / "secret.txt", kSecret + "\n");
        fs::create_directory(dir / "m");
        fs::create_symlink(dir / "secret.txt", dir / "m/link.glsl");
        CHECK(
            contains(refusal(dir / "m/link.glsl"), "a symbolic link to a file outside its folder"));
        fs::create_symlink("missing-target", dir / "m/dangling.glsl");
        CHECK(contains(refusal(dir / "m/dangling.glsl"), "cannot open"));
        test::write_file(dir / "m/real.glsl", kBrdf);
        fs::create_symlink("real.glsl", dir / "m/alias.glsl"); // inside: followed
        CHECK(load_user_shader((dir / "m/alias.glsl").string()).source.files[0] ==
              (dir / "m/alias.glsl").string());
    }

    TEST_CASE("the source size is bounded, includes counted, and a 100 MB file is not read whole")
    {
        const test::TempDir dir("user_size");
        UserLimits small;
        small.max_source_bytes = 1000;
        test::write_file(dir / "big.glsl", kBrdf + "//" + std::string(1000, 'x') + "\n");
        CHECK(contains(refusal(dir / "big.glsl", small), "over 1000 bytes"));
        test::write_file(dir / "a.glsl",
                         "#include \"b.glsl\"\n" + kBrdf + "//" + std::string(500, 'a') + "\n");
        test::write_file(dir / "b.glsl", "//" + std::string(500, 'b') + "\n");
        CHECK(contains(refusal(dir / "a.glsl", small),
                       "a.glsl:1: #include \"b.glsl\": the shader source is over 1000"));
        // Sparse: 100 MB that cost no disk; the default bound (1 MiB) stops the read.
        {
            std::ofstream(dir / "huge.glsl") << kBrdf << "//";
        }
        fs::resize_file(dir / "huge.glsl", 100u << 20);
        CHECK(contains(refusal(dir / "huge.glsl"), "over 1048576 bytes"));
    }

    TEST_CASE("the include depth is bounded: a 10000-level chain stops at 16")
    {
        const test::TempDir dir("user_depth");
        for (int i = 0; i < 10000; ++i)
            std::ofstream(dir / ("c" + std::to_string(i) + ".glsl"))
                << "#include \"c" << i + 1 << ".glsl\"\n";
        test::write_file(dir / "top.glsl", "#include \"c0.glsl\"\n" + kBrdf);
        const std::string m = refusal(dir / "top.glsl");
        CHECK(contains(m, "c15.glsl:1: #include \"c16.glsl\" refused: nested deeper than 16"));
        UserLimits deep;
        deep.max_include_depth = 3;
        CHECK(contains(refusal(dir / "top.glsl", deep), "c2.glsl:1: #include \"c3.glsl\""));
        // An include cycle is no cycle: a file is included once.
        test::write_file(dir / "p.glsl", "#include \"q.glsl\"\n" + kBrdf);
        test::write_file(dir / "q.glsl", "#include \"p.glsl\"\n");
        CHECK(load_user_shader((dir / "p.glsl").string()).source.files.size() == 2);
    }

    TEST_CASE("identifiers with the reserved prefix onlab_ or ONLAB_ are refused outside comments")
    {
        const test::TempDir dir("user_prefix");
        const auto load = [&](const std::string& text) {
            test::write_file(dir / "p.glsl", text);
            return load_user_shader((dir / "p.glsl").string());
        };
        CHECK_NOTHROW(load("// onlab_brdf in a comment\n/* ONLAB_USER_MODEL\n*/\n" + kBrdf));
        CHECK_NOTHROW(load("float my_onlab_x = 1.0; // the prefix only at the start\n" + kBrdf));
        for (const char* bad :
             {"float onlab_x = 1.0;", "#define ONLAB_Y 1", "#define Q \" onlab_q",
              "#ifdef ONLAB_USER_MODEL\n#endif", "vec3 f() { return onlab_brdf(0); }",
              "float a; /* c */ float onlab_z;"}) {
            test::write_file(dir / "p.glsl", "// one\n" + kBrdf + std::string(bad) + "\n");
            const std::string m = refusal(dir / "p.glsl");
            CHECK(contains(m, (dir / "p.glsl").string() + ":6: '"));
            CHECK(contains(m, "reserved"));
        }
    }

    TEST_CASE("token pasting and line continuations, ways around the onlab_ check, are refused")
    {
        const test::TempDir dir("user_splicing");
        const std::vector<std::pair<std::string, std::string>> cases = {
            {"#define C(a, b) a##b\nfloat C(onlab, _value) = 1.0;", "'##' (token pasting)"},
            {"float onl\\\nab_x = 1.0;", "a line ending in '\\' (a line continuation)"},
            {"// a comment \\\r\nfloat x = 1.0;", "a line ending in '\\'"}};
        for (const auto& [bad, says] : cases) {
            test::write_file(dir / "s.glsl", "// one\n" + bad + "\n" + kBrdf);
            const std::string m = refusal(dir / "s.glsl");
            CHECK(contains(m, (dir / "s.glsl").string() + ":2: "));
            CHECK(contains(m, says));
        }
        test::write_file(dir / "ok.glsl", "// a # and a \\ inside\nfloat x = 1.0; // #\n" + kBrdf);
        CHECK_NOTHROW(load_user_shader((dir / "ok.glsl").string()));
    }

    TEST_CASE("a file that ends inside a block comment or an #if is refused at the opening")
    {
        const test::TempDir dir("user_unclosed");
        const std::vector<std::pair<std::string, std::string>> cases = {
            {"/* never closed\n", ":6: this /* comment is not closed"},
            {"#if 1\n", ":6: this #if has no #endif"},
            {"#ifdef X\n#if 1\n#endif\n", ":6: this #if has no #endif"},
            {"#endif\n", ":6: an #endif with no #if"}};
        for (const auto& [bad, says] : cases) { // after user_brdf, which a comment would hide
            test::write_file(dir / "u.glsl", "// one\n" + kBrdf + bad);
            const std::string m = refusal(dir / "u.glsl");
            CAPTURE(bad);
            CHECK(contains(m, (dir / "u.glsl").string() + says));
        }
        // In an included file: it must close what it opens itself.
        test::write_file(dir / "lib.glsl", "#if 1\n");
        test::write_file(dir / "top.glsl", "#include \"lib.glsl\"\n" + kBrdf);
        CHECK(contains(refusal(dir / "top.glsl"), "lib.glsl:1: this #if has no #endif"));
        test::write_file(dir / "closed.glsl", "#if 1\n/* a\n b */\n#endif\n" + kBrdf);
        CHECK_NOTHROW(load_user_shader((dir / "closed.glsl").string()));
    }

    TEST_CASE("user_brdf: missing, or with another signature, is refused before the driver")
    {
        const test::TempDir dir("user_signature");
        test::write_file(dir / "none.glsl", "vec3 other(vec3 n) { return n; }\n// user_brdf\n");
        CHECK(contains(refusal(dir / "none.glsl"), "none.glsl: no user_brdf"));
        test::write_file(dir / "proto.glsl",
                         "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho);\n");
        CHECK(contains(refusal(dir / "proto.glsl"), "no user_brdf"));
        const std::vector<std::pair<std::string, std::string>> wrong = {
            {"vec3 user_brdf(vec3 n, vec3 l, float sigma)", "'vec3 user_brdf(vec3, vec3, float)'"},
            {"float user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)", "'float user_brdf("},
            {"vec3 user_brdf(vec3 n, vec3 l, vec3 v, vec3 sigma, vec3 rho)",
             "(vec3, vec3, vec3, vec3, vec3)"},
            {"vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, out vec3 rho)", "out"},
            {"vec3 user_brdf()", "'vec3 user_brdf()'"}};
        for (const auto& [declaration, shown] : wrong) {
            test::write_file(dir / "w.glsl",
                             "// w\n" + declaration + "\n{\n    return vec3(0.0);\n}\n");
            const std::string m = refusal(dir / "w.glsl");
            CHECK(contains(m, "w.glsl:2: user_brdf must be declared 'vec3 user_brdf(vec3 n, vec3 "
                              "l, vec3 v, float sigma, vec3 rho)'"));
            CHECK(contains(m, shown));
        }
        // Qualifiers that change nothing are taken; a prototype before the definition too.
        test::write_file(dir / "q.glsl",
                         "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho);\n"
                         "vec3 user_brdf(in vec3 n, const vec3 l, highp vec3 v,\n"
                         "               in float sigma, vec3 rho) { return rho; }\n");
        CHECK_NOTHROW(load_user_shader((dir / "q.glsl").string()));
    }

    TEST_CASE("#version only as #version 330 on line 1 of the file given, and no #line")
    {
        const test::TempDir dir("user_version");
        test::write_file(dir / "v.glsl", "#version 450 core\n" + kBrdf);
        CHECK(contains(refusal(dir / "v.glsl"), "v.glsl:1: only '#version 330 core'"));
        test::write_file(dir / "v.glsl", "// x\n#version 330 core\n" + kBrdf);
        CHECK(contains(refusal(dir / "v.glsl"), "v.glsl:2: #version belongs on line 1"));
        test::write_file(dir / "i.glsl", "#version 330\n");
        test::write_file(dir / "v.glsl", "#version 330\n#include \"i.glsl\"\n" + kBrdf);
        CHECK(contains(refusal(dir / "v.glsl"), "i.glsl:1: #version belongs on line 1"));
        test::write_file(dir / "v.glsl", kBrdf + "#line 1 0\n");
        CHECK(contains(refusal(dir / "v.glsl"), "v.glsl:5: #line is not allowed"));
        test::write_file(dir / "v.glsl", "#version 330 // GLSL 3.30\n" + kBrdf);
        CHECK_NOTHROW(load_user_shader((dir / "v.glsl").string()));
    }

    TEST_CASE(
        "#extension is kept in onlab's spelling for the program's top, any other form refused")
    {
        const test::TempDir dir("user_extension");
        test::write_file(dir / "e.glsl",
                         "#version 330 core\n  #  extension  GL_ARB_gpu_shader5:enable "
                         "// c\n" +
                             kBrdf);
        const UserShader e = load_user_shader((dir / "e.glsl").string());
        CHECK(e.extensions == std::vector<std::string>{"#extension GL_ARB_gpu_shader5 : enable"});
        CHECK(e.source.text.find("extension") == std::string::npos); // its line left empty
        for (const char* bad : {"#extension GL_x", "#extension GL_x : on",
                                "#extension GL_x : enable int a;", "#extension 9x : warn"}) {
            CAPTURE(bad);
            test::write_file(dir / "b.glsl",
                             "#version 330 core\n" + std::string(bad) + "\n" + kBrdf);
            CHECK(contains(refusal(dir / "b.glsl"), "b.glsl:2: #extension must read"));
        }
    }

    TEST_CASE("two uniforms on one line are refused: each has its own annotation")
    {
        const test::TempDir dir("user_uniform_line");
        test::write_file(dir / "u.glsl", "#version 330 core\nuniform float a; uniform float b; "
                                         "// @param(0, 1, 0)\n" +
                                             kBrdf);
        CHECK(contains(refusal(dir / "u.glsl"), "u.glsl:2: one uniform a line"));
    }

    TEST_CASE("@param: annotated float uniforms become parameters, any other uniform is refused")
    {
        const test::TempDir dir("user_params");
        test::write_file(dir / "p.glsl",
                         "#version 330 core\nuniform float k; // @param(0, 2, 0.5)\n"
                         "uniform highp float s;//@param( -1e-3 ,1e3,1 ) the scale\n" +
                             kBrdf);
        const UserShader s = load_user_shader((dir / "p.glsl").string());
        REQUIRE(s.params.size() == 2);
        CHECK(s.params[0].name == "k");
        CHECK(s.params[0].min == 0);
        CHECK(s.params[0].max == 2);
        CHECK(s.params[0].value == 0.5);
        CHECK(s.params[0].line == 2);
        CHECK(s.params[1].name == "s");
        CHECK(s.params[1].min == -1e-3);
        CHECK(s.params[1].value == 1);
        CHECK(describe_user_params(s, {{"s", 3}}) == "k=0.5 (default), s=3");

        const std::vector<std::pair<std::string, std::string>> bad = {
            {"uniform float k;", "uniform 'k' has no annotation"},
            {"uniform float k; // @param(0, 2)", "has no annotation"},
            {"uniform float k; // @param(0, 2,   " + std::string(300, ' ') + "1)",
             "the @param annotation of 'k' is longer than 256 characters"},
            {"uniform float k; // @param(0, 2, 3)", "MIN <= DEFAULT <= MAX"},
            {"uniform float k; // @param(2, 0, 1)", "MIN <= DEFAULT <= MAX"},
            {"uniform float k; // @param(0, inf, 1)", "three finite numbers"},
            {"uniform vec3 c; // @param(0, 1, 1)", "must each be 'uniform float NAME;"},
            {"uniform sampler2D t;", "must each be"},
            {"uniform float a, b; // @param(0, 1, 1)", "must each be"},
            {"uniform float k\n; // @param(0, 1, 1)", "on one line"},
            {"uniform float k; // @param(0, 1, 1)\nuniform float k; // @param(0, 1, 1)",
             "declared twice"}};
        for (const auto& [declaration, what] : bad) {
            test::write_file(dir / "b.glsl", "// b\n" + declaration + "\n" + kBrdf);
            const std::string m = refusal(dir / "b.glsl");
            CHECK(contains(m, "b.glsl:"));
            CHECK(contains(m, what));
        }
    }

    TEST_CASE("--param: NAME=VALUE parsed, unknown names and values out of range refused")
    {
        UserParams values;
        parse_user_param("k=0.25", values);
        parse_user_param("s=1e-2", values);
        parse_user_param("k=1", values); // a later one overrides
        CHECK(values == UserParams{{"k", 1.0}, {"s", 0.01}});
        for (const char* bad : {"k", "=1", "k=", "k=abc", "k=nan", "k=1e999"})
            CHECK(contains(test::usage_error([&] { parse_user_param(bad, values); }), "--param '"));

        const test::TempDir dir("user_param_check");
        test::write_file(dir / "p.glsl", "uniform float k; // @param(0, 2, 0.5)\n" + kBrdf);
        const std::vector<UserShader> shaders{load_user_shader((dir / "p.glsl").string())};
        CHECK_NOTHROW(check_user_params(shaders, {{"k", 2}}));
        CHECK_NOTHROW(check_user_params(shaders, {}));
        const std::string range = test::usage_error([&] {
            check_user_params(shaders, {{"k", 3}});
        });
        CHECK(contains(range, "--param k=3: outside [0, 2], the range declared at "));
        CHECK(contains(range, "p.glsl:1"));
        const std::string unknown = test::usage_error([&] {
            check_user_params(shaders, {{"kk", 1}});
        });
        CHECK(contains(unknown, "--param kk: unknown (did you mean 'k'?) (declared: k)"));
        CHECK(contains(test::usage_error([&] {
                           check_user_params({}, {{"k", 1}});
                       }),
                       "no user model declares a parameter"));
    }

    TEST_CASE("megabyte-long lines are refused or compiled, never a crash (std::regex recurses)")
    {
        const test::TempDir dir("user_long_lines");
        const std::string x(900000, 'x');
        test::write_file(dir / "def.glsl", "#define X " + x + "\n");
        CHECK(contains(refusal(dir / "def.glsl"), "no user_brdf"));
        test::write_file(dir / "param.glsl",
                         "uniform float k; // @param(" + x + ", 2, 1)\n" + kBrdf);
        CHECK(contains(refusal(dir / "param.glsl"),
                       "the @param annotation of 'k' is longer than 256 characters"));
        test::write_file(dir / "inc.glsl", "#include \"" + x + "\"\n" + kBrdf);
        CHECK(contains(refusal(dir / "inc.glsl"), "an #include line longer than 1024"));
        test::write_file(dir / "ver.glsl", "#version 330 " + x + "\n" + kBrdf);
        CHECK(contains(refusal(dir / "ver.glsl"), "only '#version 330 core'"));
        test::write_file(dir / "comment.glsl",
                         "/*\n#line 1 " + std::string(900000, '1') + "\n*/\n" + kBrdf);
        const UserShader commented = load_user_shader((dir / "comment.glsl").string());
        // A long undeclared name: the driver's log quotes it, its translation cuts it.
        test::write_file(dir / "name.glsl", kBrdf + "float f() { return a" + x + "; }\n");
        const UserShader named = load_user_shader((dir / "name.glsl").string());
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        CHECK_NOTHROW(gl::Program(library, "fullscreen.vert", "eval.frag", {}, &commented));
        const std::string m = test::usage_error(
            [&] { gl::Program(library, "fullscreen.vert", "eval.frag", {}, &named); });
        CHECK(m.rfind((dir / "name.glsl").string() + ":5: ", 0) == 0);
        CHECK(m.size() < 600);
    }
}
