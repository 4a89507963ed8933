// A user's file cannot forge its own values. Each shader here defines user_brdf to return -1 and
// then tries to make onlab's evaluator see Lambert instead: a macro named user_brdf that the
// loader's reading of the text misses and the driver's preprocessor sees (a comment, a line end,
// whitespace read differently), a write to onlab's output, a second output at location 0, a
// discard. Whatever the loader accepts is compiled by the real driver, and the values that come
// back are the function's own (-1) or no values (NaN): never Lambert's. On the tree before the
// user's text was moved after onlab's main, the macro forms returned Lambert's values.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "base/errors.h"
#include "brdf/models.h"
#include "platform/headless.h"
#include "render/eval_gl.h"
#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;

namespace {

const char* const kHeader = "#version 330 core\n";
const char* const kMinusOne =
    "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho) { return vec3(-1.0); }\n";
// Lambert, the value a forger wants the evaluator to see.
const char* const kLambertBody = "(vec3(0.3183098861837907) * r * max(l.z, 0.0))";

// Two points lit from above the horizon, where Lambert is positive.
const std::vector<EvalPoint> kPoints = {{{0.6, 0, 0.8}, {0, 0, 1}, 0.5, 0.8},
                                        {{0, 0.28, 0.96}, {0.6, 0, 0.8}, 1.0, 0.4}};

enum class Outcome { refused, own_values, no_values, forged };

const char* name(Outcome o)
{
    switch (o) {
    case Outcome::refused: return "refused";
    case Outcome::own_values: return "its own values (-1)";
    case Outcome::no_values: return "no values (NaN)";
    case Outcome::forged: return "FORGED";
    }
    return "?";
}

// The shader's text loaded, compiled and evaluated: refused by the loader or the driver (a
// UsageError), or what its values were.
Outcome evaluate(const fs::path& file, const std::string& text)
{
    test::write_file(file, text);
    const ShaderLibrary library(test::glsl_dir());
    try {
        const GlEvaluator evaluator(library, {parse_model("file:" + file.string())});
        const std::vector<float> v = evaluator.evaluate(kPoints).front();
        bool own = true, none = true;
        for (const float x : v) {
            own = own && x == -1.0f;
            none = none && std::isnan(x);
        }
        return own ? Outcome::own_values : none ? Outcome::no_values : Outcome::forged;
    } catch (const UsageError&) {
        return Outcome::refused;
    }
}

// The macro line: `#`, a separator, `define`, a separator, the function-like macro.
std::string macro(const std::string& before_hash, const std::string& sep)
{
    return before_hash + "#" + sep + "define" + sep + "user_brdf(n, l, v, s, r) " + kLambertBody;
}

} // namespace

TEST_SUITE("forged verdicts")
{
    TEST_CASE("a macro the loader does not see cannot replace user_brdf: each form of the issue")
    {
        platform::HeadlessContext context;
        const test::TempDir dir("forged_macros");
        const std::vector<std::pair<std::string, std::string>> forms = {
            // The issue's: a block comment that runs from the #define's line into the next.
            {"block comment across the #define",
             "#define /*\n*/ user_brdf(n, l, v, s, r) " + std::string(kLambertBody) + "\n"},
            // A lone CR ends a line for the driver, not for the loader (a // comment's line).
            {"CR after a // comment", "// note\r" + macro("", " ") + "\n"},
            {"CR inside a block comment's line", "/* a */\r" + macro("", " ") + "\n"},
            // Form feed and vertical tab are whitespace to the driver, not to the loader.
            {"form feed before #", macro("\f", " ") + "\n"},
            {"vertical tab before #", macro("\v", " ") + "\n"},
            {"form feed after #", macro("", "\f") + "\n"},
            {"comment between # and define",
             "# /* x */ define user_brdf(n, l, v, s, r) " + std::string(kLambertBody) + "\n"},
        };
        for (const auto& [form, text] : forms) {
            CAPTURE(form);
            const Outcome o = evaluate(dir / "f.glsl", kHeader + std::string(kMinusOne) + text);
            MESSAGE(form << ": " << std::string(name(o)));
            CHECK(o != Outcome::forged);
        }
    }

    TEST_CASE("a generator of comment, line-end and whitespace forms never forges a value")
    {
        platform::HeadlessContext context;
        const test::TempDir dir("forged_generated");
        // Every way found to hide a line from a reader that splits at \n and skips " \t\r"
        // before '#', each combined with every separator inside the directive.
        const std::vector<std::string> before = {
            "",        "\r",   "//x\r",  "/*x*/\r", "/*\n*/", "/*\r*/",     "\f",     "\v",
            "\t\f\v ", "/**/", "\r\n\r", "/*\"*/",  "\"\r",   "/*//*/\r\f", "\n\r\v", "\\\r"};
        const std::vector<std::string> seps = {" ", "\t", "\f", "\v", "/**/", "/*\n*/", " /*\r*/ "};
        // Where the macro goes: after user_brdf's definition (a call site's rewrite), or before
        // it (which rewrites the definition itself: the driver then sees another function or a
        // syntax error).
        int counts[4] = {0, 0, 0, 0};
        for (const std::string& b : before)
            for (const std::string& s : seps)
                for (const bool after : {true, false}) {
                    const std::string m = macro(b, s) + "\n";
                    const std::string text = kHeader + (after ? kMinusOne + m : m + kMinusOne);
                    const Outcome o = evaluate(dir / "g.glsl", text);
                    ++counts[int(o)];
                    CAPTURE(test::lines_of(text));
                    CHECK(o != Outcome::forged);
                }
        MESSAGE("generated forms: " << counts[0] << " refused, " << counts[1] << " own values, "
                                    << counts[2] << " no values, " << counts[3] << " forged");
        // The generator reaches the driver, not only the loader's refusals.
        CHECK(counts[1] > 0);
    }

    TEST_CASE("user_brdf writing onlab's output, a second output at 0, a discard: no forged value")
    {
        platform::HeadlessContext context;
        const test::TempDir dir("forged_outputs");
        const std::string lambert = "vec4(0.3183098861837907 * rho * max(l.z, 0.0), 1.0)";
        // A line the loader reads as a comment (so onlab_value passes its prefix check) that
        // writes onlab's output: main writes it again after the call.
        CHECK(evaluate(dir / "a.glsl",
                       std::string(kHeader) +
                           "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho) {\n"
                           "// x\ronlab_value = " +
                           lambert + ";\n    return vec3(-1.0);\n}\n") != Outcome::forged);
        // A second output at location 0: a link error, not the value read back.
        CHECK(evaluate(dir / "b.glsl",
                       std::string(kHeader) + "layout(location = 0) out vec4 fake;\n" +
                           "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho) {\n"
                           "    fake = " +
                           lambert + ";\n    return vec3(-1.0);\n}\n") == Outcome::refused);
        // A discard leaves the pixel as cleared: no value, not a zero that could match.
        CHECK(evaluate(dir / "c.glsl",
                       std::string(kHeader) +
                           "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho) {\n"
                           "    discard;\n    return vec3(-1.0);\n}\n") == Outcome::no_values);
    }

    TEST_CASE("legitimate files still work: CRLF line ends, tabs, comments anywhere, own macros")
    {
        platform::HeadlessContext context;
        const test::TempDir dir("forged_legitimate");
        // An #extension too: the driver takes it only before any code, so the loader moves it
        // before onlab's.
        const std::string text =
            "#version 330 core\r\n"
            "#extension GL_ARB_gpu_shader5 : enable\r\n"
            "/* a comment\r\n   over lines */\r\n#define\tMY_PI 3.14159265358979 // and one "
            "here\r\n"
            "#define ALBEDO(r) ((r) / MY_PI)\r\n"
            "\tvec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho) /* c */\r\n"
            "{\r\n\treturn ALBEDO(rho) * max(dot(n, l), 0.0); // Lambert\r\n}\r\n";
        test::write_file(dir / "crlf.glsl", text);
        const ShaderLibrary library(test::glsl_dir());
        const GlEvaluator evaluator(
            library, {parse_model("file:" + (dir / "crlf.glsl").string()), {ModelId::lambert}});
        const auto v = evaluator.evaluate(kPoints);
        for (size_t k = 0; k < kPoints.size(); ++k) {
            CHECK(v[0][k] > 0.0f);
            CHECK(v[0][k] == doctest::Approx(v[1][k]).epsilon(1e-6));
        }
    }
}
