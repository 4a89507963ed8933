// The command line as a user meets it: outputs, formats, and bad input (one line naming the bad
// value, exit code 2, no output file left behind).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <OpenImageIO/imagebuf.h>

#include "base/format.h"
#include "base/numbers.h"
#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace {

// tests/data/oren_nayar_values.csv's inputs as eval's CSV, every row as the file writes it.
std::string reference_input()
{
    std::string csv = "theta_i,theta_r,phi,sigma,rho\n";
    for (const test::ReferenceRow& r : test::reference_values())
        csv += r.inputs + "\n";
    return csv;
}

std::vector<std::string> split(const std::string& line)
{
    std::vector<std::string> out;
    size_t start = 0;
    while (true) {
        const size_t c = line.find(',', start);
        out.push_back(line.substr(start, c - start));
        if (c == std::string::npos)
            return out;
        start = c + 1;
    }
}

// Exit code 2, exactly one line on stderr containing `needle`, nothing on stdout.
void check_refused(const test::RunResult& r, const std::string& needle)
{
    CAPTURE(r.err);
    CHECK(r.exit_code == 2);
    CHECK(test::lines_of(r.err).size() == 1);
    CHECK(r.err.find(needle) != std::string::npos);
    CHECK(r.out.empty());
}

} // namespace

TEST_SUITE("cli")
{
    TEST_CASE("eval writes the input columns then one %.9g column per model, on both backends")
    {
        const std::vector<test::ReferenceRow> rows = test::reference_values();
        REQUIRE(rows.size() == 16); // the file's rows: a file cut short fails here
        const char* models[] = {"lambert", "on-full", "on-full-l1", "on-simple", "on-simple-057"};
        for (const char* backend : {"cpu", "gl"}) {
            CAPTURE(backend);
            const test::RunResult r =
                test::run_onlab({"eval", "--backend", backend, "--models",
                                 "lambert,on-full,on-full-l1,on-simple,on-simple-057"},
                                reference_input());
            REQUIRE_MESSAGE(r.exit_code == 0, r.err);
            const std::vector<std::string> lines = test::lines_of(r.out);
            REQUIRE(lines.size() == rows.size() + 1);
            CHECK(
                lines[0] ==
                "theta_i,theta_r,phi,sigma,rho,lambert,on-full,on-full-l1,on-simple,on-simple-057");
            for (size_t row = 0; row < rows.size(); ++row) {
                CAPTURE(rows[row].inputs);
                const std::vector<std::string> cols = split(lines[row + 1]);
                REQUIRE(cols.size() == 10);
                CHECK(lines[row + 1].rfind(rows[row].inputs + ",", 0) == 0); // echoed as given
                for (int m = 0; m < 5; ++m) {
                    CAPTURE(models[m]);
                    const double v = std::stod(cols[5 + m]);
                    CHECK(cols[5 + m] == format_text("%.9g", v));
                    // cpu: 9 significant digits; gl: float, within 1e-5 in pi Lr/(rho E0). The
                    // file is unclamped, eval clamps at 0 (its one negative, on-full-l1's).
                    const double tol = std::string(backend) == "cpu" ? 1e-8 : 1e-5 / kPi;
                    CHECK(std::abs(v - std::max(rows[row].value.at(models[m]), 0.0)) <= tol);
                }
            }
        }
    }

    TEST_CASE("eval with no --models prints every model")
    {
        const test::RunResult r = test::run_onlab({"eval"}, reference_input());
        REQUIRE(r.exit_code == 0);
        CHECK(test::lines_of(r.out)[0] ==
              "theta_i,theta_r,phi,sigma,rho,lambert,on-full,on-full-l1,on-simple,on-simple-057,"
              "chapter-full,chapter-simple,fujii,eon,eon-approx,on-simple+lut,on-simple-057+lut,"
              "chapter-simple+lut,on-full+lut,on-full-l1+lut");
    }

    TEST_CASE("eval refuses bad CSV with the line and the value")
    {
        const std::string h = "theta_i,theta_r,phi,sigma,rho\n";
        check_refused(test::run_onlab({"eval"}, ""), "expected the header");
        check_refused(test::run_onlab({"eval"}, "theta,phi\n0,0\n"), "line 1: expected the header");
        check_refused(test::run_onlab({"eval"}, h + "0,0,0,0.5,1\n0,0,0,0.5\n"),
                      "stdin line 3: expected 5 comma-separated values");
        check_refused(test::run_onlab({"eval"}, h + "0,0,0,0.5,1,7\n"), "line 2: expected 5");
        check_refused(test::run_onlab({"eval"}, h + "0,abc,0,0.5,1\n"),
                      "line 2: theta_r 'abc' is not a finite number");
        check_refused(test::run_onlab({"eval"}, h + "0,0,nan,0.5,1\n"),
                      "phi 'nan' is not a finite");
        check_refused(test::run_onlab({"eval"}, h + "inf,0,0,0.5,1\n"), "theta_i 'inf'");
        check_refused(test::run_onlab({"eval"}, h + "0,0,0,-0.1,1\n"), "sigma -0.1 is negative");
        check_refused(test::run_onlab({"eval"}, h + "0,0,0,0.1,1.5\n"),
                      "rho 1.5 is outside [0, 1]");
        // Degrees where radians belong (the row): the line, the column and a hint.
        check_refused(test::run_onlab({"eval"}, h + "30,60,0,0.5,1\n"),
                      "onlab: stdin line 2: theta_i 30 is outside [0, pi] radians; in degrees? 30 "
                      "deg is 0.523598776 rad");
        check_refused(test::run_onlab({"eval"}, h + "0.5,1,90,0.5,1\n"),
                      "stdin line 2: phi 90 is outside [-2 pi, 2 pi] radians; in degrees?");
        check_refused(test::run_onlab({"eval"}, h + "0,0,0,1e20,1\n"), "sigma 1e20 is above 1e6");
        check_refused(test::run_onlab({"eval", "--models", "lambert,oren"}, h),
                      "unknown model 'oren'");
        check_refused(test::run_onlab({"eval", "--backend", "vulkan"}, h), "--backend 'vulkan'");
        check_refused(test::run_onlab({"eval", "--backend", "gl", "--glsl-dir", "/nonexistent"}, h),
                      "glsl directory '/nonexistent' does not exist");
    }

    TEST_CASE("truth reads eval's CSV within its own domain, theta in [0, pi/2]")
    {
        const std::string input = reference_input();
        const test::RunResult r = test::run_onlab({"truth", "--samples", "200"}, input);
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        CHECK(test::lines_of(r.out).size() == test::lines_of(input).size());
        const std::string h = "theta_i,theta_r,phi,sigma,rho\n";
        check_refused(test::run_onlab({"truth"}, h + "0.5,2,0,0.5,1\n"),
                      "onlab: stdin line 2: theta_r 2 is outside [0, pi/2] radians (light and "
                      "viewer above the surface)\n");
        check_refused(test::run_onlab({"truth"}, h + "30,60,0,0.5,1\n"),
                      "in degrees? 30 deg is 0.523598776 rad");
    }

    TEST_CASE("render writes PNG (8-bit sRGB) and EXR (linear float) with metadata")
    {
        const test::TempDir dir("render_formats");
        for (const char* name : {"a.png", "a.exr"}) {
            CAPTURE(name);
            const test::RunResult r =
                test::run_onlab({"render", "--out", (dir / name).string(), "--size", "320x180"});
            REQUIRE_MESSAGE(r.exit_code == 0, r.err);
            OIIO::ImageBuf img((dir / name).string());
            REQUIRE(img.read());
            CHECK(img.spec().width == 320);
            CHECK(img.spec().height == 180);
            CHECK(img.spec().nchannels == 3);
            const bool exr = std::string(name).find(".exr") != std::string::npos;
            CHECK(img.spec().format == (exr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8));
            CHECK(img.spec().get_string_attribute("onlab:models") ==
                  "lambert,on-full,on-simple,on-simple+lut");
            CHECK(img.spec().get_string_attribute("onlab:renderer").find("llvmpipe") !=
                  std::string::npos);
            CHECK(img.spec().get_string_attribute("onlab:light").find("theta=45") !=
                  std::string::npos);
            // The background: linear 0.04 in EXR; sRGB-encoded in PNG (0.04 -> 0.2227).
            float px[3];
            img.getpixel(0, 0, px);
            CHECK(px[0] == doctest::Approx(exr ? 0.04 : 0.2227).epsilon(exr ? 1e-6 : 0.01));
        }
    }

    TEST_CASE("render refuses bad arguments with one line and leaves no file")
    {
        const test::TempDir dir("render_bad");
        const std::string out = (dir / "x.png").string();
        auto render = [&](std::vector<std::string> extra) {
            std::vector<std::string> args = {"render", "--out", out, "--size", "64x64"};
            args.insert(args.end(), extra.begin(), extra.end());
            return test::run_onlab(args);
        };
        check_refused(render({"--models", "lambert,on-fill"}), "unknown model 'on-fill'");
        check_refused(render({"--sigmas", "0,-0.5"}), "sigma -0.5 is negative");
        check_refused(render({"--sigmas", "0,nan"}), "sigma 'nan' is not a finite number");
        check_refused(render({"--sigmas", "0,inf"}), "sigma 'inf'");
        check_refused(render({"--sigmas", "0,2e6"}), "sigma 2e6 is above 1e6");
        check_refused(render({"--rho", "1.5"}), "--rho '1.5'");
        check_refused(render({"--light", "45"}), "--light '45'");
        check_refused(render({"--size", "0x10"}), "--size '0x10'");
        check_refused(render({"--size", "64by64"}), "--size '64by64'");
        check_refused(render({"--size", "100000x64"}), "--size 100000x64");
        // Within GL's limit but beyond this machine's memory (refused with the figure) or beyond
        // what the driver allocates (single-sampled, the impostors need a quarter of the mesh's
        // 4x MSAA memory, which may fit): one line naming the size either way.
        check_refused(render({"--size", "16384x16384"}), "--size 16384x16384: ");
        check_refused(render({"--glsl-dir", "/nonexistent"}), "glsl directory '/nonexistent'");
        check_refused(render({"--bogus"}), "--bogus");
        CHECK_FALSE(fs::exists(out));
        check_refused(test::run_onlab({"render", "--out", (dir / "no/such/dir/x.png").string()}),
                      "does not exist");
        check_refused(test::run_onlab({"render", "--out", (dir / "x.jpg").string()}),
                      "must be .png or .exr");
        // Nothing at all was left in the directory, temporaries included.
        CHECK(fs::is_empty(dir.path()));
    }

    TEST_CASE("render names the file and line of a broken shader")
    {
        const test::TempDir dir("render_broken_glsl");
        fs::copy(test::glsl_dir(), dir / "glsl", fs::copy_options::recursive);
        std::ofstream(dir / "glsl/sphere.frag", std::ios::app) << "this is not glsl\n";
        const int last_line =
            static_cast<int>(test::lines_of(test::read_file(dir / "glsl/sphere.frag")).size());
        const test::RunResult r = test::run_onlab(
            {"render", "--out", (dir / "x.png").string(), "--glsl-dir", (dir / "glsl").string()});
        CAPTURE(r.err);
        CHECK(r.exit_code == 2);
        CHECK(r.err.rfind("onlab: glsl/sphere.frag:" + std::to_string(last_line) + ": ", 0) == 0);
        CHECK_FALSE(fs::exists(dir / "x.png"));
    }

    TEST_CASE("an existing output is replaced whole, never half-written")
    {
        const test::TempDir dir("render_replace");
        const fs::path out = dir / "x.png";
        std::ofstream(out) << "old";
        // A failing render (bad model, found after the file check) keeps the old file.
        CHECK(test::run_onlab({"render", "--out", out.string(), "--models", "nope"}).exit_code ==
              2);
        CHECK(test::read_file(out) == "old");
        CHECK(test::run_onlab({"render", "--out", out.string(), "--size", "64x36"}).exit_code == 0);
        CHECK(test::read_file(out).substr(1, 3) == "PNG");
        CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}) == 1);
    }

    TEST_CASE("lut writes the tables as EXR, and the chapter's keeps its singular texel")
    {
        const test::TempDir dir("lut");
        REQUIRE(
            test::run_onlab({"lut", "--chapter", "--out", (dir / "c.exr").string()}).exit_code ==
            0);
        REQUIRE(
            test::run_onlab({"lut", "--size", "64", "--out", (dir / "o.exr").string()}).exit_code ==
            0);
        OIIO::ImageBuf chapter((dir / "c.exr").string());
        REQUIRE(chapter.read());
        CHECK(chapter.spec().width == 512);
        float v = 0;
        // Texel x holds VdotN = 2x/512 - 1. At x = y = 384 both are 0.5: sin(60) tan(60) = 1.5.
        chapter.getpixel(384, 384, &v, 1);
        CHECK(v == doctest::Approx(1.5).epsilon(1e-5));
        // At x = y = 256 both are 0: acosf(0) rounds above pi/2 and tanf gives about -2.3e7.
        chapter.getpixel(256, 256, &v, 1);
        CHECK(v < -1e7);
        OIIO::ImageBuf onlab((dir / "o.exr").string());
        REQUIRE(onlab.read());
        CHECK(onlab.spec().width == 64);
        // Texel k holds u = sqrt(1 - cos) = k/63: at k = 0 (cos 1) the value is 0; everywhere
        // finite.
        onlab.getpixel(0, 0, &v, 1);
        CHECK(v == 0.0f);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                onlab.getpixel(x, y, &v, 1);
                CHECK(std::isfinite(v));
            }
        check_refused(test::run_onlab({"lut", "--size", "0", "--out", (dir / "z.exr").string()}),
                      "--size '0'");
        check_refused(test::run_onlab({"lut", "--out", (dir / "z.png").string()}), "as .exr");
    }

    TEST_CASE("--help and --version exit 0")
    {
        const test::RunResult help = test::run_onlab({"render", "--help"});
        CHECK(help.exit_code == 0);
        CHECK(help.out.find("--sigmas") != std::string::npos);
        const test::RunResult version = test::run_onlab({"--version"});
        CHECK(version.exit_code == 0);
        CHECK(version.out.rfind("onlab ", 0) == 0);
        check_refused(test::run_onlab({}),
                      "a subcommand is required, one of: render, window, eval, compare, bench, "
                      "stability, lut, albedo, truth");
        CHECK(help.out.find("TEXT") == std::string::npos);
        CHECK(help.out.find("--size WxH") != std::string::npos);
    }

    TEST_CASE("--version names a platform it cannot start as unavailable, and still exits 0")
    {
        // glvnd's libEGL (Debian's) finds no EGL driver where its vendor list names none.
        const test::RunResult version = test::run_onlab(
            {"--version"}, "", {"__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json"});
        CHECK(version.exit_code == 0);
        CHECK(version.out.find("\n  OSMesa: ") != std::string::npos);
        CHECK(version.out.find("\n  EGL: unavailable: EGL: ") != std::string::npos);
        CHECK(version.err.empty());
    }

    TEST_CASE("a misspelt option or model gets the name most likely meant")
    {
        check_refused(test::run_onlab({"render", "--sigma", "0.5"}),
                      "onlab: unknown option '--sigma' of render (did you mean '--sigmas'?)");
        check_refused(test::run_onlab({"render", "--models", "lambert,on-fill"}),
                      "unknown model 'on-fill' (did you mean 'on-full'?)");
        check_refused(
            test::run_onlab({"eval", "--models", "eon-aprox"}, "theta_i,theta_r,phi,sigma,rho\n"),
            "unknown model 'eon-aprox' (did you mean 'eon-approx'?)");
        check_refused(test::run_onlab({"rendr"}),
                      "unknown subcommand 'rendr' (did you mean 'render'?)");
    }

    TEST_CASE("--max-error with --models: one note on stderr, and the budget's models drawn")
    {
        const test::TempDir dir("max_error_note");
        const test::RunResult r = test::run_onlab(
            {"render", "--size", "96x54", "--max-error", "0.05", "--models", "lambert,eon", "--out",
             (dir / "x.png").string(), "--report", (dir / "r.json").string()});
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const std::vector<std::string> lines = test::lines_of(r.err);
        REQUIRE(lines.size() == 2);
        CHECK(lines[0] == "onlab: note: --max-error chooses every sphere's model (the cheapest "
                          "within the budget, of the models the error table measured); --models "
                          "'lambert,eon' sets only the number of rows");
        CHECK(lines[1].rfind("onlab: wrote ", 0) == 0);
        const std::string report = test::read_file(dir / "r.json");
        CHECK(report.find("\"eon\"") == std::string::npos); // eon is not in the table
        // Without --models: no note.
        const test::RunResult quiet = test::run_onlab({"render", "--size", "96x54", "--max-error",
                                                       "0.05", "--out", (dir / "y.png").string()});
        REQUIRE(quiet.exit_code == 0);
        CHECK(test::lines_of(quiet.err).size() == 1);
        // A refusal stays one line, the note left out.
        check_refused(test::run_onlab({"render", "--max-error", "0.05", "--models", "lambert",
                                       "--out", (dir / "z.tiff").string()}),
                      "must be .png or .exr");
    }
}
