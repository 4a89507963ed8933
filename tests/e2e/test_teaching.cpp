// The teaching outputs end to end: labels by default, `onlab plot` against `onlab eval`, sweeps
// frame by frame, and --roughness against --sigmas.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include <OpenImageIO/imagebuf.h>

#include "base/format.h"
#include "base/numbers.h"
#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace {

std::vector<std::string> fields(const std::string& line)
{
    std::vector<std::string> out;
    std::stringstream in(line);
    std::string f;
    while (std::getline(in, f, ','))
        out.push_back(f);
    return out;
}

void run_ok(const std::vector<std::string>& args)
{
    const test::RunResult r = test::run_onlab(args);
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
}

// Every subimage's pixels (a GIF's frames), as 8-bit values.
std::vector<std::vector<unsigned char>> frames_of(const fs::path& path)
{
    std::vector<std::vector<unsigned char>> frames;
    for (int k = 0;; ++k) {
        OIIO::ImageBuf buf(path.string(), k, 0);
        if (!buf.read(k, 0, true, OIIO::TypeDesc::UINT8))
            break;
        std::vector<unsigned char> px(size_t(buf.spec().image_pixels()) * buf.nchannels());
        buf.get_pixels(buf.roi(), OIIO::TypeDesc::UINT8, px.data());
        frames.push_back(std::move(px));
    }
    return frames;
}

} // namespace

TEST_SUITE("e2e")
{
    TEST_CASE("onlab plot's values are eval's values, times pi, sample for sample")
    {
        const test::TempDir dir("plot_eval");
        for (const char* kind : {"plane", "theta-i"}) {
            CAPTURE(kind);
            run_ok({"plot", "--kind", kind, "--models", "lambert,on-full,chapter-simple,eon",
                    "--sigmas", "0,0.7", "--rho", "0.6", "--theta-i", "30,75", "--view", "20",
                    "--out", (dir / "p.png").string(), "--csv", (dir / "p.csv").string()});
            const std::vector<std::string> rows = test::lines_of(test::read_file(dir / "p.csv"));
            REQUIRE(rows.front() == "model,sigma,r,x_deg,theta_i,theta_r,phi,rho,pi_Lr_over_E0");
            // One eval per model, on exactly the plotted inputs.
            std::map<std::string, std::string> input;
            std::map<std::string, std::vector<double>> plotted;
            for (size_t k = 1; k < rows.size(); ++k) {
                const std::vector<std::string> f = fields(rows[k]);
                REQUIRE(f.size() == 9);
                std::string& in = input[f[0]];
                if (in.empty())
                    in = "theta_i,theta_r,phi,sigma,rho\n";
                in += f[4] + "," + f[5] + "," + f[6] + "," + f[1] + "," + f[7] + "\n";
                plotted[f[0]].push_back(std::stod(f[8]));
                if (f[0] == "lambert") // independently: rho/pi cos(theta_i), times pi
                    CHECK(std::stod(f[8]) == doctest::Approx(0.6 * std::cos(std::stod(f[4]))));
            }
            REQUIRE(plotted.size() == 4);
            for (const auto& [model, in] : input) {
                CAPTURE(model);
                const test::RunResult e =
                    test::run_onlab({"eval", "--backend", "cpu", "--models", model}, in);
                REQUIRE_MESSAGE(e.exit_code == 0, e.err);
                const std::vector<std::string> out = test::lines_of(e.out);
                REQUIRE(out.size() == plotted[model].size() + 1);
                for (size_t k = 1; k < out.size(); ++k) {
                    const double v = kPi * std::stod(fields(out[k]).back()),
                                 p = plotted[model][k - 1];
                    REQUIRE(std::abs(v - p) <= 1e-8 * std::max(1.0, std::abs(p)));
                }
            }
            OIIO::ImageBuf png((dir / "p.png").string());
            REQUIRE(png.read());
            CHECK(png.spec().width == 1200);
        }
    }

    TEST_CASE("a sweep is the same bytes twice, and each bare frame is render at its value")
    {
        const test::TempDir dir("sweep");
        const std::vector<std::string> grid = {"--size",          "320x160",  "--models",
                                               "lambert,on-full", "--sigmas", "0,1"};
        const auto with = [&](std::vector<std::string> args) {
            args.insert(args.end(), grid.begin(), grid.end());
            return args;
        };
        run_ok(
            with({"render", "--sweep", "light-theta=0:80:3", "--out", (dir / "a.gif").string()}));
        run_ok(
            with({"render", "--sweep", "light-theta=0:80:3", "--out", (dir / "b.gif").string()}));
        const auto a = frames_of(dir / "a.gif"), b = frames_of(dir / "b.gif");
        REQUIRE(a.size() == 3);
        REQUIRE(b.size() == 3);
        for (size_t k = 0; k < a.size(); ++k) {
            CAPTURE(k);
            CHECK(a[k] == b[k]);
            if (k > 0)
                CHECK(a[k] != a[k - 1]); // the light moved, and the caption says so
        }
        CHECK(test::read_file(dir / "a.gif") == test::read_file(dir / "b.gif"));
        // Unlabelled PNG frames: each the bytes of `render` with the frame's light.
        run_ok(with({"render", "--no-labels", "--sweep", "light-theta=0:80:3", "--out",
                     (dir / "f-%02d.png").string()}));
        const char* lights[] = {"0,135", "40,135", "80,135"};
        for (int k = 0; k < 3; ++k) {
            CAPTURE(k);
            const std::string name = format_text("f-%02d.png", k);
            // A name a frame: OpenImageIO's cache would serve a rewritten file's old pixels.
            const std::string one = "one-" + name;
            run_ok(with(
                {"render", "--no-labels", "--light", lights[k], "--out", (dir / one).string()}));
            const test::Comparison c =
                test::compare_images(dir / name, dir / one, dir / ("diff-" + one));
            CHECK_MESSAGE(c.ok, c.message);
        }
        CHECK(!fs::exists(dir / "f-03.png"));
    }

    TEST_CASE("a sweep of sigma or r draws one column a frame at the swept value")
    {
        const test::TempDir dir("sweep_sigma");
        run_ok({"render", "--no-labels", "--sweep", "r=0:0.5:2", "--size", "200x200", "--models",
                "on-full", "--out", (dir / "r-%d.png").string()});
        run_ok({"render", "--no-labels", "--roughness", "0.5", "--size", "200x200", "--models",
                "on-full", "--out", (dir / "one.png").string()});
        const test::Comparison c =
            test::compare_images(dir / "r-1.png", dir / "one.png", dir / "diff.png");
        CHECK_MESSAGE(c.ok, c.message);
    }

    TEST_CASE("--roughness r draws what --sigmas draws at sigma of r, and says r")
    {
        // r = 0.4218 is sigma 0.5 to four digits (docs/roughness.md's table).
        const test::TempDir dir("roughness");
        run_ok({"render", "--roughness", "0.4218", "--size", "200x200", "--models", "fujii",
                "--out", (dir / "r.png").string()});
        run_ok({"render", "--sigmas", "0.5", "--size", "200x200", "--models", "fujii", "--out",
                (dir / "s.png").string()});
        OIIO::ImageBuf r((dir / "r.png").string());
        REQUIRE(r.read());
        const std::string rs = r.spec().get_string_attribute("onlab:roughness_r"),
                          sigmas = r.spec().get_string_attribute("onlab:sigmas");
        CAPTURE(rs);
        CAPTURE(sigmas);
        CHECK(rs.rfind("0.4218 (r in [0, 1]", 0) == 0);
        CHECK(sigmas.rfind("0.500", 0) == 0);
        // Only the labels differ: r against sigma above the column.
        run_ok({"render", "--no-labels", "--roughness", "0.4218", "--size", "200x200", "--models",
                "fujii", "--out", (dir / "rb.png").string()});
        run_ok({"render", "--no-labels", "--sigmas", "0.5", "--size", "200x200", "--models",
                "fujii", "--out", (dir / "sb.png").string()});
        const test::Comparison c =
            test::compare_images(dir / "rb.png", dir / "sb.png", dir / "d.png");
        CHECK_MESSAGE(c.ok, c.message);
        CHECK(test::read_file(dir / "r.png") != test::read_file(dir / "s.png"));
    }

    TEST_CASE(
        "labels are the default, --no-labels leaves the bare grid, and bad sweeps are refused")
    {
        const test::TempDir dir("labels_default");
        run_ok({"render", "--size", "320x180", "--out", (dir / "l.png").string()});
        run_ok({"render", "--labels", "--size", "320x180", "--out", (dir / "L.png").string()});
        run_ok({"render", "--no-labels", "--size", "320x180", "--out", (dir / "n.png").string()});
        CHECK(test::read_file(dir / "l.png") == test::read_file(dir / "L.png"));
        CHECK(test::read_file(dir / "l.png") != test::read_file(dir / "n.png"));
        for (const std::vector<std::string>& bad :
             {std::vector<std::string>{"--sweep", "light-thetaa=0:80:3"},
              {"--sweep", "light-theta=0:80"},
              {"--sweep", "light-theta=0:200:3"},
              {"--sweep", "sigma=0:1:0"},
              {"--sweep", "r=0:0.95:3"},
              {"--roughness", "0.95"},
              {"--roughness", "0.5", "--sigmas", "0.5"},
              {"--labels", "--no-labels"}}) {
            std::vector<std::string> args = {"render", "--out", (dir / "x.gif").string()};
            args.insert(args.end(), bad.begin(), bad.end());
            const test::RunResult r = test::run_onlab(args);
            CAPTURE(r.err);
            CHECK(r.exit_code == 2);
            CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        }
        // A sweep needs a .gif or a numbered name; a plain render does not take .gif.
        CHECK(
            test::run_onlab({"render", "--sweep", "sigma=0:1:2", "--out", (dir / "x.png").string()})
                .exit_code == 2);
        CHECK(test::run_onlab({"render", "--out", (dir / "x.gif").string()}).exit_code == 2);
        CHECK(!fs::exists(dir / "x.gif"));
    }
}
