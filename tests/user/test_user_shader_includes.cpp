// user/user_shader.h: the #include lines a user's file may write, the bounds on the files and lines
// an expansion takes, links resolved both ways, and the --param and --report texts that no test
// of test_user_shader.cpp reaches.
#include <doctest/doctest.h>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>

#include "base/errors.h"
#include "support.h"
#include "usage_error.h"
#include "user/user_shader.h"

using namespace onlab;
namespace fs = std::filesystem;

namespace {

const std::string kBrdf = "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                          "{\n    return rho / 3.14159265 * max(dot(n, l), 0.0);\n}\n";

// The refusal of loading `file`: one line.
std::string refusal(const fs::path& file)
{
    const std::string m = test::usage_error([&] { load_user_shader(file.string()); });
    CAPTURE(m);
    CHECK(m.find('\n') == std::string::npos);
    CHECK(m.size() < 600);
    return m;
}

// `file` with `first` on line 1 and user_brdf after it: the refusal of loading it.
std::string refusal_of(const fs::path& file, const std::string& first)
{
    test::write_file(file, first + "\n" + kBrdf);
    return refusal(file);
}

// A UNIX socket bound at `path`: stat sees a file, open(2) refuses it (ENXIO). Closed at once,
// the name stays.
void make_socket(const fs::path& path)
{
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    REQUIRE(path.native().size() < sizeof address.sun_path);
    std::strcpy(address.sun_path, path.c_str());
    const int s = socket(AF_UNIX, SOCK_STREAM, 0);
    REQUIRE(s >= 0);
    const int bound = bind(s, reinterpret_cast<const sockaddr*>(&address), sizeof address);
    close(s);
    REQUIRE(bound == 0);
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

TEST_SUITE("user shader includes")
{
    TEST_CASE("an #include must be a quoted file outside every #if")
    {
        const test::TempDir dir("user_include_forms");
        test::write_file(dir / "a.glsl", "float a;\n");
        const fs::path file = dir / "i.glsl";
        const std::string at = file.string() + ":1: ";
        for (const char* bad : {"#include <a.glsl>", "#include a.glsl", "# include \"a.glsl"})
            CHECK(refusal_of(file, bad) == at + "#include needs a quoted \"file\"");
        for (const char* opening : {"#ifdef X", "#ifndef X", "#if 1", "  #  if defined(X)"}) {
            CAPTURE(opening);
            test::write_file(file, "// x\n" + std::string(opening) +
                                       "\n#include \"a.glsl\"\n#endif\n" + kBrdf);
            CHECK(refusal(file) == file.string() +
                                       ":3: #include inside #if/#ifdef is not supported "
                                       "(includes expand unconditionally)");
        }
        // After the #endif, the same include is taken.
        test::write_file(file, "#ifdef X\n#endif\n#include \"a.glsl\"\n" + kBrdf);
        CHECK(load_user_shader(file.string()).source.files.size() == 2);
    }

    TEST_CASE("an include of nothing, of the folder itself or of a ... name is refused")
    {
        const test::TempDir dir("user_include_names");
        fs::create_directory(dir / "sub");
        const fs::path file = dir / "n.glsl";
        const std::string include = file.string() + ":1: #include \"";
        CHECK(refusal_of(file, "#include \"\"") ==
              include + "\" refused: an absolute path (includes are relative to the file)");
        // The folder resolves inside and exists: opened, it is no regular file.
        CHECK(refusal_of(file, "#include \".\"") == include + ".\": not a regular file");
        CHECK(refusal_of(file, "#include \"sub/..\"") == include + "sub/..\": not a regular file");
        CHECK(refusal_of(file, "#include \"sub/...\"") ==
              include + "sub/...\" refused: a hidden file or folder (...)");
        CHECK(refusal_of(file, "#include \"sub/../..\"") ==
              include + "sub/../..\" refused: it climbs out of the shader's folder");
    }

    TEST_CASE("a dangling link is judged by its target, written relative or absolute")
    {
        const test::TempDir dir("user_include_links");
        fs::create_directory(dir / "m");
        const fs::path file = dir / "m/l.glsl";
        const std::string include = file.string() + ":1: #include \"";
        fs::create_symlink("../no-such.glsl", dir / "m/rel_out.glsl");
        CHECK(refusal_of(file, "#include \"rel_out.glsl\"") ==
              include + "rel_out.glsl\" refused: it resolves outside the shader's folder (a "
                        "symbolic link)");
        fs::create_symlink("no-such.glsl", dir / "m/rel_in.glsl");
        CHECK(refusal_of(file, "#include \"rel_in.glsl\"") ==
              include + "rel_in.glsl\" refused: no such file");
        fs::create_symlink(dir / "m/no-such.glsl", dir / "m/abs_in.glsl");
        CHECK(refusal_of(file, "#include \"abs_in.glsl\"") ==
              include + "abs_in.glsl\" refused: no such file");
        // Through a chain of relative links that stays inside, to a file that exists: taken.
        test::write_file(dir / "m/sub/real.glsl", "float r;\n");
        fs::create_symlink("sub/real.glsl", dir / "m/hop1.glsl");
        fs::create_symlink("hop1.glsl", dir / "m/hop2.glsl");
        test::write_file(file, "#include \"hop2.glsl\"\n" + kBrdf);
        CHECK(load_user_shader(file.string()).source.files.size() == 2);
    }

    TEST_CASE("a chain of dangling links is followed 40 links deep, no further")
    {
        const test::TempDir dir("user_link_chain");
        fs::create_directory(dir / "m");
        // Links m/cN/l0 -> l1 -> ... -> l(N-1) -> an absolute path outside, which is missing.
        const auto chain = [&](int n) {
            const fs::path folder = dir / "m" / ("c" + std::to_string(n));
            fs::create_directory(folder);
            for (int i = 0; i + 1 < n; ++i)
                fs::create_symlink("l" + std::to_string(i + 1) + ".glsl",
                                   folder / ("l" + std::to_string(i) + ".glsl"));
            fs::create_symlink(dir / "outside.glsl",
                               folder / ("l" + std::to_string(n - 1) + ".glsl"));
            const std::string target = "c" + std::to_string(n) + "/l0.glsl";
            return refusal_of(dir / "m/top.glsl", "#include \"" + target + "\"");
        };
        // Within the bound the chain's end is found, outside; at 40 links the resolution stops
        // short of it (too many levels), and the include is refused as missing.
        CHECK(contains(chain(39), "refused: it resolves outside the shader's folder"));
        CHECK(contains(chain(40), "refused: no such file"));
    }

    TEST_CASE("a file whose last line has no newline keeps that line, and a call is no declaration")
    {
        const test::TempDir dir("user_last_line");
        // The call's first ')' is followed by ',': not a declaration of user_brdf, passed over.
        test::write_file(dir / "u.glsl",
                         kBrdf + "vec3 twice(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                                 "{\n    if (sigma > 1.0) return rho;\n"
                                 "    else user_brdf(normalize(n), l, v, sigma, rho);\n"
                                 "    return rho;\n}");
        const UserShader u = load_user_shader((dir / "u.glsl").string());
        REQUIRE(u.source.lines.size() == 1);
        CHECK(u.source.lines[0].size() == 10);
        CHECK(u.source.lines[0].back() == "}");
    }

    TEST_CASE("a call after else or do is a call, not a declaration of user_brdf")
    {
        const test::TempDir dir("user_else_call");
        for (const char* statement :
             {"if (sigma > 1.0) return rho; else user_brdf(n, l, v, sigma, rho);",
              "do user_brdf(n, l, v, sigma, rho); while (false);"}) {
            CAPTURE(statement);
            test::write_file(dir / "u.glsl",
                             kBrdf +
                                 "vec3 twice(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                                 "{\n    " +
                                 std::string(statement) + "\n    return rho;\n}\n");
            CHECK_NOTHROW(load_user_shader((dir / "u.glsl").string()));
        }
        // A declaration with the wrong type before it is still refused.
        test::write_file(dir / "u.glsl", kBrdf + "float user_brdf(vec3 n, vec3 l, vec3 v, float "
                                                 "sigma, vec3 rho);\n");
        CHECK_THROWS_WITH_AS(load_user_shader((dir / "u.glsl").string()),
                             doctest::Contains("user_brdf must be declared"), UsageError);
    }

    TEST_CASE("a socket is a file stat sees but open refuses: cannot open, in one line")
    {
        const test::TempDir dir("user_socket");
        make_socket(dir / "s.glsl");
        const fs::path file = dir / "top.glsl";
        CHECK(refusal_of(file, "#include \"s.glsl\"") ==
              file.string() + ":1: #include \"s.glsl\": cannot open (" + std::strerror(ENXIO) +
                  ")");
        CHECK(refusal(dir / "s.glsl") ==
              (dir / "s.glsl").string() + ": cannot open (" + std::strerror(ENXIO) + ")");
    }

    TEST_CASE("at most 1000 files: ids times kLineStride must stay a GLSL int")
    {
        const test::TempDir dir("user_many_files");
        std::string includes;
        for (int i = 0; i < 1000; ++i) {
            const std::string name = "f" + std::to_string(i) + ".glsl";
            test::write_file(dir / name, "float f" + std::to_string(i) + ";\n");
            includes += "#include \"" + name + "\"\n";
        }
        // The file given and 999 includes: 1000 files, taken.
        const size_t cut = includes.find("#include \"f999.glsl\"");
        test::write_file(dir / "fits.glsl", includes.substr(0, cut) + kBrdf);
        CHECK(load_user_shader((dir / "fits.glsl").string()).source.files.size() == 1000);
        test::write_file(dir / "over.glsl", includes + kBrdf);
        CHECK(refusal(dir / "over.glsl") == (dir / "over.glsl").string() +
                                                ":1000: #include \"f999.glsl\": more than 1000 "
                                                "files included");
    }

    TEST_CASE("a user file of kLineStride lines or more is refused, given or included")
    {
        const test::TempDir dir("user_long_file");
        const std::string limit = std::to_string(kLineStride - 1);
        // kBrdf's 4 lines and blank ones: kLineStride - 1 lines fit, kLineStride do not.
        test::write_file(dir / "fits.glsl", kBrdf + std::string(kLineStride - 5, '\n'));
        CHECK(load_user_shader((dir / "fits.glsl").string()).source.lines[0].size() ==
              kLineStride - 1);
        test::write_file(dir / "long.glsl", kBrdf + std::string(kLineStride - 4, '\n'));
        CHECK(refusal(dir / "long.glsl") ==
              (dir / "long.glsl").string() + ": longer than " + limit + " lines");
        test::write_file(dir / "blank.glsl", std::string(kLineStride, '\n'));
        CHECK(refusal_of(dir / "top.glsl", "#include \"blank.glsl\"") ==
              (dir / "top.glsl").string() + ":1: #include \"blank.glsl\": longer than " + limit +
                  " lines");
    }

    TEST_CASE("--param unknown lists the declared names, --report says none without parameters")
    {
        const test::TempDir dir("user_param_texts");
        test::write_file(dir / "k.glsl", "uniform float k; // @param(0, 2, 0.5)\n" + kBrdf);
        test::write_file(dir / "s.glsl", "uniform float shine; // @param(0, 1, 1)\n" + kBrdf);
        test::write_file(dir / "none.glsl", kBrdf);
        const std::vector<UserShader> shaders{load_user_shader((dir / "k.glsl").string()),
                                              load_user_shader((dir / "s.glsl").string())};
        // No name near enough to suggest one: the declared names only.
        CHECK(test::usage_error([&] {
                  check_user_params(shaders, {{"zzzz", 1}});
              }) == "--param zzzz: unknown (declared: k, shine)");
        const UserShader none = load_user_shader((dir / "none.glsl").string());
        CHECK(describe_user_params(none, {}) == "none");
        CHECK(describe_user_params(none, {{"k", 1}}) == "none"); // another model's value
        CHECK(describe_user_params(shaders[1], {}) == "shine=1 (default)");
    }
}
