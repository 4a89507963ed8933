// file:PATH models on the command line: eval --backend gl, compare, stability, albedo --backend
// gl with --param; and every bad input refused with one line, exit code 2 and nothing written.
#include <doctest/doctest.h>

#include <fstream>

#include "support.h"
#include "user_shader_support.h"

using namespace onlab;
namespace fs = std::filesystem;
using test::check_refusal;
using test::user_data_file;

namespace {

const std::string kInput =
    "theta_i,theta_r,phi,sigma,rho\n0.5,0.7,1.0,0.5,0.8\n1.2,0.3,3.0,1.0,0.5\n";

const std::string kScaled = "#version 330 core\n"
                            "uniform float k; // @param(0, 2, 1)\n"
                            "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                            "{\n    return k * rho / 3.14159265358979 * max(dot(n, l), 0.0);\n}\n";

} // namespace

TEST_SUITE("user shaders")
{
    TEST_CASE("eval --backend gl: a copy of on-full as a user file gives on-full's values")
    {
        const test::RunResult r =
            test::run_onlab({"eval", "--backend", "gl", "--models",
                             "on-full,file:" + user_data_file("on-full.glsl")},
                            kInput);
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        const std::vector<std::string> lines = test::lines_of(r.out);
        REQUIRE(lines.size() == 3);
        CHECK(lines[0] ==
              "theta_i,theta_r,phi,sigma,rho,on-full,file:" + user_data_file("on-full.glsl"));
        for (size_t i = 1; i < 3; ++i) {
            const size_t last = lines[i].rfind(',');
            const size_t before = lines[i].rfind(',', last - 1);
            CHECK(lines[i].substr(before + 1, last - before - 1) == lines[i].substr(last + 1));
        }
    }

    TEST_CASE("--param sets a user uniform, and its default applies otherwise")
    {
        const test::TempDir dir("e2e_user_param");
        test::write_file(dir / "k.glsl", kScaled);
        const std::string model = "file:" + (dir / "k.glsl").string();
        const auto value = [&](const std::vector<std::string>& extra) {
            std::vector<std::string> args = {"eval", "--backend", "gl", "--models",
                                             model + ",lambert"};
            args.insert(args.end(), extra.begin(), extra.end());
            const test::RunResult r = test::run_onlab(args, kInput);
            REQUIRE_MESSAGE(r.exit_code == 0, r.err);
            const std::string row = test::lines_of(r.out)[1]; // ...,user,lambert
            const size_t last = row.rfind(','), before = row.rfind(',', last - 1);
            return std::make_pair(std::stod(row.substr(before + 1, last - before - 1)),
                                  std::stod(row.substr(last + 1)));
        };
        const auto [user_default, lambert] = value({});
        CHECK(user_default == doctest::Approx(lambert).epsilon(1e-6));
        const auto [user_half, lambert_again] = value({"--param", "k=0.5", "--param", "k=0.25"});
        CHECK(user_half == doctest::Approx(0.25 * lambert_again).epsilon(1e-6));
    }

    TEST_CASE("bad input to eval: one line, exit 2, nothing on stdout")
    {
        const test::TempDir dir("e2e_user_bad");
        test::write_file(dir / "k.glsl", kScaled);
        test::write_file(dir / "broken.glsl",
                         "#version 330 core\n\n"
                         "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                         "{\n    return rho * not_declared;\n}\n");
        test::write_file(dir / "none.glsl", "vec3 f(vec3 n) { return n; }\n");
        test::write_file(dir / "sig.glsl",
                         "vec3 user_brdf(vec3 n, vec3 l, float sigma) { return n; }\n");
        test::write_file(dir / "prefix.glsl",
                         "const float onlab_pi = 3.14;\n"
                         "vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)\n"
                         "{ return rho; }\n");
        const auto eval = [&](const std::string& file, std::vector<std::string> extra = {},
                              const std::string& backend = "gl") {
            std::vector<std::string> args = {"eval", "--backend", backend, "--models",
                                             "file:" + (dir / file).string()};
            args.insert(args.end(), extra.begin(), extra.end());
            return test::run_onlab(args, kInput);
        };
        check_refusal(eval("missing.glsl"), (dir / "missing.glsl").string() + ": cannot open");
        check_refusal(eval("broken.glsl"), (dir / "broken.glsl").string() + ":5: ");
        check_refusal(eval("broken.glsl"), "not_declared");
        check_refusal(eval("none.glsl"), "no user_brdf");
        check_refusal(eval("sig.glsl"), "sig.glsl:1: user_brdf must be declared");
        check_refusal(eval("prefix.glsl"), "prefix.glsl:1: 'onlab_pi' starts with onlab_");
        check_refusal(eval("k.glsl", {"--param", "q=1"}), "--param q: unknown");
        check_refusal(eval("k.glsl", {"--param", "k=3"}), "--param k=3: outside [0, 2]");
        check_refusal(eval("k.glsl", {"--param", "k"}), "expected NAME=VALUE");
        check_refusal(eval("k.glsl", {}, "cpu"), "has no C++ reference: use --backend gl");
        check_refusal(test::run_onlab({"eval", "--backend", "gl", "--models", "file:"}, kInput),
                      "needs a path");
    }

    TEST_CASE("compare, stability and albedo take user models, and a bad one writes nothing")
    {
        const test::TempDir dir("e2e_user_commands");
        test::write_file(dir / "k.glsl", kScaled);
        const std::string model = "file:" + (dir / "k.glsl").string();
        const test::RunResult c = test::run_onlab({"compare", "--backend", "gl", "--models", model,
                                                   "--reference", "lambert", "--param", "k=0.5"});
        REQUIRE_MESSAGE(c.exit_code == 0, c.err);
        // Half of Lambert: the error in pi Lr/(rho E0) is half of cos(theta_i), 0.5 at most.
        CHECK(c.out.find("| " + model + " | 0.5 |") != std::string::npos);
        // What the figures were measured on: the files read and the parameters' values.
        CHECK(c.out.find("\n" + model + ": files " + (dir / "k.glsl").string() +
                         "; params k=0.5\n") != std::string::npos);
        check_refusal(test::run_onlab({"compare", "--models", model}), "use --backend gl");
        check_refusal(test::run_onlab({"compare", "--backend", "gl", "--reference", model}),
                      "--reference model 'file:");

        const fs::path json = dir / "s.json", md = dir / "a.md";
        const test::RunResult s =
            test::run_onlab({"stability", "--models", model, "--json", json.string()});
        REQUIRE_MESSAGE(s.exit_code == 0, s.err);
        CHECK(test::read_file(json).find("\"model\"") != std::string::npos);
        fs::remove(json);
        check_refusal(test::run_onlab({"stability", "--models", model, "--param", "k=9", "--json",
                                       json.string()}),
                      "outside [0, 2]");
        CHECK(!fs::exists(json));
        check_refusal(
            test::run_onlab({"albedo", "--backend", "gl", "--models",
                             "file:" + (dir / "nope.glsl").string(), "--markdown", md.string()}),
            "cannot open");
        CHECK(!fs::exists(md));
        check_refusal(test::run_onlab({"albedo", "--models", model}), "use --backend gl");
    }

    TEST_CASE("albedo --backend gl agrees with the CPU on the built-in models, and takes a user's")
    {
        const std::vector<std::string> common = {
            "albedo", "--models", "lambert,on-full,eon", "--sigmas", "0,1", "--angles", "0,1.2"};
        const test::RunResult cpu = test::run_onlab(common);
        std::vector<std::string> gl_args = common;
        gl_args.insert(gl_args.end(), {"--backend", "gl"});
        const test::RunResult gl = test::run_onlab(gl_args);
        REQUIRE_MESSAGE(cpu.exit_code == 0, cpu.err);
        REQUIRE_MESSAGE(gl.exit_code == 0, gl.err);
        const auto a = test::lines_of(cpu.out), b = test::lines_of(gl.out);
        REQUIRE(a.size() == 13);
        REQUIRE(b.size() == a.size());
        for (size_t i = 1; i < a.size(); ++i) {
            CAPTURE(a[i]);
            CAPTURE(b[i]);
            CHECK(a[i].substr(0, a[i].rfind(',')) == b[i].substr(0, b[i].rfind(',')));
            CHECK(std::stod(b[i].substr(b[i].rfind(',') + 1)) ==
                  doctest::Approx(std::stod(a[i].substr(a[i].rfind(',') + 1))).epsilon(1e-6));
        }
        const test::RunResult user = test::run_onlab({"albedo", "--backend", "gl", "--models",
                                                      "file:" + user_data_file("lambert.glsl"),
                                                      "--sigmas", "0", "--angles", "0"});
        REQUIRE_MESSAGE(user.exit_code == 0, user.err);
        CHECK(test::lines_of(user.out).size() == 2);
        CHECK(std::stod(user.out.substr(user.out.rfind(',') + 1)) ==
              doctest::Approx(1).epsilon(1e-6));
    }
}
