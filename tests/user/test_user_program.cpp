// A user's BRDF compiled into onlab's programs (gl::Program with a UserBrdf of
// user/user_shader.h): compile and link errors named PATH:LINE in one line, and no name of onlab's
// own stages that a user's file could clash with.
#include <doctest/doctest.h>

#include <cctype>
#include <regex>

#include "gl/gl.h"
#include "platform/headless.h"
#include "support.h"
#include "usage_error.h"
#include "user/user_shader.h"
#include "user/user_shader_checks.h"

using namespace onlab;

namespace {

const std::string kBrdf = "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                          "{\n    return rho / 3.14159265 * max(dot(n, l), 0.0);\n}\n";

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

bool is_word(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The global names that onlab's files of `source` declare (both sides of every #if, so stricter
// than the compiler): a word at brace and parenthesis depth 0 after a type or qualifier and
// before ( ; = [ , or a struct's {, and each #define's name. A crude parser for onlab's own style.
std::vector<std::string> onlab_globals(const ExpandedSource& source)
{
    std::vector<std::string> names;
    for (size_t id = 0; id < source.files.size(); ++id) {
        if (source.is_user_file(id))
            continue;
        std::vector<std::string> tokens;
        int braces = 0, parens = 0;
        for (const std::string& line : strip_comments(source.lines[id])) {
            const size_t first = line.find_first_not_of(" \t");
            if (first != std::string::npos && line[first] == '#') {
                static const std::regex define_re(R"(^\s*#\s*define\s+(\w+).*)");
                std::smatch m;
                if (std::regex_match(line, m, define_re))
                    names.push_back(m[1].str());
                continue;
            }
            for (size_t i = 0; i < line.size();) {
                size_t end = i + 1;
                if (is_word(line[i]))
                    while (end < line.size() && is_word(line[end]))
                        ++end;
                const std::string t = line.substr(i, end - i);
                i = end;
                if (t == " " || t == "\t")
                    continue;
                if (braces == 0 && parens == 0)
                    tokens.push_back(t);
                braces += t == "{" ? 1 : t == "}" ? -1 : 0;
                parens += t == "(" ? 1 : t == ")" ? -1 : 0;
                if ((t == "{" || t == "(") && braces + parens == 1)
                    tokens.push_back(t); // what follows a name at depth 0
            }
        }
        for (size_t k = 1; k + 1 < tokens.size(); ++k) {
            const std::string& next = tokens[k + 1];
            const bool declares = next == "(" || next == ";" || next == "=" || next == "[" ||
                                  next == "," || (next == "{" && tokens[k - 1] == "struct");
            if (declares && is_word(tokens[k][0]) && is_word(tokens[k - 1][0]) &&
                !std::isdigit(static_cast<unsigned char>(tokens[k][0])))
                names.push_back(tokens[k]);
        }
    }
    return names;
}

} // namespace

TEST_SUITE("user program")
{
    TEST_CASE("a user program whose link fails is named by its PATH, in one line")
    {
        const test::TempDir dir("gl_user_link");
        // Compiles (a prototype is enough for the compiler), but the linker finds no definition.
        test::write_file(dir / "u.glsl",
                         "#version 330 core\nvec3 helper(vec3 r);\n"
                         "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                         "{\n    return helper(rho);\n}\n");
        const UserShader user = load_user_shader((dir / "u.glsl").string());
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        const std::string m = test::usage_error(
            [&] { gl::Program(library, "fullscreen.vert", "eval.frag", {}, &user); });
        CAPTURE(m);
        CHECK(m.rfind((dir / "u.glsl").string() +
                          ": link failed (glsl/fullscreen.vert + glsl/eval.frag): ",
                      0) == 0);
        CHECK(contains(m, "helper"));
        CHECK(m.find('\n') == std::string::npos);
        CHECK(m.substr(m.size() - 2) != "\\n"); // the driver's closing newline, not escaped
    }

    TEST_CASE("a compile error in an included user file is named PATH:LINE in one line")
    {
        const test::TempDir dir("user_compile");
        test::write_file(dir / "u/main.glsl",
                         "#version 330 core\n#include \"lib/helper.glsl\"\n"
                         "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                         "{\n    return helper(rho);\n}\n");
        test::write_file(
            dir / "u/lib/helper.glsl",
            "// helper\nvec3 helper(vec3 r)\n{\n    return r * undeclared_thing;\n}\n");
        const UserShader user = load_user_shader((dir / "u/main.glsl").string());
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        const std::string m = test::usage_error(
            [&] { gl::Program(library, "fullscreen.vert", "eval.frag", {}, &user); });
        CAPTURE(m);
        CHECK(m.rfind((dir / "u/lib/helper.glsl").string() + ":4: ", 0) == 0);
        CHECK(contains(m, "undeclared_thing"));
        CHECK(contains(m, "(in:     return r * undeclared_thing;)"));
        CHECK(m.find('\n') == std::string::npos);

        // In the file given, after a #version line: the numbering is the user's own.
        test::write_file(dir / "u/top.glsl",
                         "#version 330 core\n\n" + kBrdf + "float f() { return 1.0 }\n");
        const UserShader top = load_user_shader((dir / "u/top.glsl").string());
        const std::string t = test::usage_error(
            [&] { gl::Program(library, "fullscreen.vert", "eval.frag", {}, &top); });
        CHECK(t.rfind((dir / "u/top.glsl").string() + ":7: ", 0) == 0);

        // A long line is quoted cut, with its control characters escaped.
        test::write_file(dir / "u/long.glsl", kBrdf + "float g() { return bad_name" +
                                                  std::string(500, ' ') + "\x1b[31m; }\n");
        const UserShader longer = load_user_shader((dir / "u/long.glsl").string());
        const std::string l = test::usage_error(
            [&] { gl::Program(library, "fullscreen.vert", "eval.frag", {}, &longer); });
        CAPTURE(l);
        CHECK(l.size() < 600);
        CHECK(l.find('\x1b') == std::string::npos);
        CHECK(l.find('\n') == std::string::npos);

        // The copies of onlab's models compile: a user program holds no onlab BRDF code, so
        // their names (lambert, on_full, PI...) clash with nothing.
        for (const char* name : {"lambert", "on-full", "on-simple", "eon"}) {
            const UserShader copy = load_user_shader(
                (test::source_dir() / "tests/data/user" / (std::string(name) + ".glsl")).string());
            CHECK_NOTHROW(gl::Program(library, "fullscreen.vert", "eval.frag", {}, &copy));
        }
    }

    TEST_CASE("in a user program every global name of onlab's own stages starts with onlab_")
    {
        const test::TempDir dir("user_isolation");
        // The names onlab's eval.frag and library used before the prefix, all the user's now.
        test::write_file(dir / "names.glsl",
                         "uniform float u_model; // @param(0, 1, 0)\n"
                         "uniform float u_light_sigma; // @param(0, 1, 0)\n"
                         "const float PI = 3.0;\nconst int MODEL_LAMBERT = 0;\nfloat o_value;\n"
                         "struct Roughness { float r; };\nvec3 lambert(vec3 n) { return n; }\n" +
                             kBrdf);
        const UserShader user = load_user_shader((dir / "names.glsl").string());
        const ShaderLibrary library(test::glsl_dir());
        const auto programs = {std::pair<const char*, const char*>{"fullscreen.vert", "eval.frag"},
                               {"sphere.vert", "sphere.frag"},
                               {"impostor.vert", "sphere.frag"}};
        for (const auto& [vertex, fragment] : programs) {
            if (!contains(test::read_file(test::glsl_dir() / fragment), "#include \"onlab:brdf\""))
                continue; // not a program a user model is drawn with
            for (const char* stage : {vertex, fragment}) {
                CAPTURE(stage);
                const ExpandedSource s = library.load(stage, {}, &user);
                const std::vector<std::string> names = onlab_globals(s);
                for (const std::string& name : names) {
                    CAPTURE(name);
                    CHECK((name == "main" || name.rfind("onlab_", 0) == 0 ||
                           name.rfind("ONLAB_", 0) == 0));
                }
            }
        }
        // The parser finds what it must (a parser that found nothing would pass the loop above).
        std::string found;
        for (const std::string& n : onlab_globals(library.load("eval.frag", {}, &user)))
            found += n + " ";
        CAPTURE(found);
        CHECK(onlab_globals(library.load("eval.frag", {}, &user)) ==
              std::vector<std::string>{"onlab_light_sigma", "onlab_view_rho", "onlab_model",
                                       "onlab_use_lut", "onlab_value", "main"});
        // And it compiles: none of the user's names clashes with onlab's.
        platform::HeadlessContext context;
        CHECK_NOTHROW(gl::Program(library, "fullscreen.vert", "eval.frag", {}, &user));
    }
}
