// cli/user_child.h and its options: which runs fork (a user model among the command's, never
// built-ins alone), the child's bounds from --memory-limit and --timeout on every command that
// takes a user model (the window's memory only), the fields its result comes back in, and
// --allow-models, the way to let a scene's file: models lie outside the scene's folder.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "base/parse.h"
#include "cli/render_window.h"
#include "cli/user_child.h"
#include "cli_helpers.h"
#include "support.h"

using namespace onlab;
using onlab::test::parse_words;
using onlab::test::usage_error;
namespace fs = std::filesystem;

TEST_SUITE("a user model's child process")
{
    TEST_CASE("only a user model makes a child: built-in models run in onlab's own process")
    {
        UserLimits limits;
        limits.memory_bytes = size_t(3) << 30;
        const UserChild builtin =
            user_child(parse_model_list("lambert,on-full,on-simple+lut"), limits, 30, "rendering");
        CHECK(!builtin.isolated);
        const UserChild user =
            user_child(parse_model_list("lambert,file:a.glsl,file:b\x1b.glsl,file:a.glsl"), limits,
                       30, "rendering");
        CHECK(user.isolated);
        CHECK(user.limits.memory_bytes == (size_t(3) << 30));
        CHECK(user.limits.seconds == 30);
        // Each user model once, with its control characters escaped.
        CHECK(user.limits.what == "rendering file:a.glsl, " + printable("file:b\x1b.glsl"));
        CHECK(user.limits.what.find('\x1b') == std::string::npos);
        CHECK(user.limits.memory_option == "--memory-limit");
        CHECK(user.limits.time_option == "--timeout");
    }

    TEST_CASE("the child's fields come back whole, and a cut or malformed reply is refused")
    {
        const std::vector<std::string> fields = {"", std::string("a\0b", 3),
                                                 std::string(70000, 'x')};
        const std::string bytes = pack(fields);
        CHECK(unpack(bytes, 3) == fields);
        CHECK_THROWS_AS(unpack(bytes, 2), EnvironmentError);
        CHECK_THROWS_AS(unpack(bytes.substr(0, bytes.size() - 1), 3), EnvironmentError);
        CHECK_THROWS_AS(unpack(bytes.substr(0, 4), 3), EnvironmentError);
        CHECK(unpack("", 0).empty());
    }

    TEST_CASE("--memory-limit on every command with user models, --timeout on all but window")
    {
        const std::vector<std::string> bounds = {"--memory-limit", "3G", "--timeout", "42"};
        const auto with = [&](std::vector<std::string> words) {
            words.insert(words.end(), bounds.begin(), bounds.end());
            return parse_words(words);
        };
        const size_t three = size_t(3) << 30;
        const CommandLine render = with({"render"});
        CHECK(render.render.limits.memory_bytes == three);
        CHECK(render.render.timeout == 42);
        const CommandLine eval = with({"eval"});
        CHECK(eval.eval.limits.memory_bytes == three);
        CHECK(eval.eval.timeout == 42);
        const CommandLine compare = with({"compare"});
        CHECK(compare.compare.limits.memory_bytes == three);
        CHECK(compare.compare.timeout == 42);
        const CommandLine bench = with({"bench"});
        CHECK(bench.bench.limits.memory_bytes == three);
        CHECK(bench.bench.timeout == 42);
        const CommandLine albedo = with({"albedo"});
        CHECK(albedo.albedo.limits.memory_bytes == three);
        CHECK(albedo.albedo.timeout == 42);
        const CommandLine stability = with({"stability"});
        CHECK(stability.stability.limits.memory_bytes == three);
        CHECK(stability.stability.timeout == 42);
        CHECK(parse_words({"window", "--memory-limit", "3G"}).window.grid.limits.memory_bytes ==
              three);
        CHECK(usage_error([] {
                  parse_words({"window", "--timeout", "42"});
              }).find("--timeout") != std::string::npos);
    }
}

TEST_SUITE("--allow-models")
{
    TEST_CASE("--allow-models lets a scene's file: model lie in another folder, and only with "
              "--scene")
    {
        const test::TempDir dir("allow_models");
        test::write_file(dir / "shaders/m.glsl",
                         "#version 330 core\nvec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, "
                         "vec3 rho)\n{\n    return rho * max(l.z, 0.0) / 3.14159265;\n}\n");
        test::write_file(
            dir / "scenes/s.json",
            "{\"objects\": [{\"type\": \"grid\", \"rows\": [\"file:../shaders/m.glsl\"], "
            "\"sigmas\": [0]}]}");
        RenderArgs a;
        a.scene = (dir / "scenes/s.json").string();
        CHECK(usage_error([&] { scene_from(a); }).find("no such shader in the scene's folder") !=
              std::string::npos);
        a.allow_models = {(dir / "shaders").string()};
        const GridScene scene = scene_from(a);
        REQUIRE(scene.rows.size() == 1);
        CHECK(scene.rows[0].user_file == (dir / "scenes/../shaders/m.glsl").lexically_normal());
        a.allow_models = {(dir / "nowhere").string()};
        CHECK(usage_error([&] { scene_from(a); }) ==
              "--allow-models '" + (dir / "nowhere").string() + "': not a folder");
        RenderArgs no_scene;
        no_scene.allow_models = {(dir / "shaders").string()};
        CHECK(usage_error([&] { scene_from(no_scene); }) ==
              "--allow-models '" + (dir / "shaders").string() +
                  "' without --scene: it widens only a scene file's folder");
        CHECK(parse_words({"render", "--allow-models", "a", "--allow-models", "b"})
                  .render.allow_models == std::vector<std::string>{"a", "b"});
    }
}
