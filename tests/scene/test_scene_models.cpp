// A scene file's `file:PATH` models: read from the scene's folder, and only from there (or from
// an --allow-models folder), with links resolved, as check confines a shader's includes. A file
// outside and a file that does not exist get the same refusal, so that a stranger's scene learns
// nothing of what lies outside (file:/etc/shadow).
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "base/errors.h"
#include "scene/scene_file.h"
#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;

namespace {

// dir/scene/ with a shader, a subfolder's, and links; dir/other/ and dir/secret.glsl beside it.
struct Tree {
    test::TempDir dir;
    fs::path scene_dir, other;
    explicit Tree(const std::string& name)
        : dir(name), scene_dir(dir / "scene"), other(dir / "other")
    {
        for (const fs::path& f : {scene_dir / "m.glsl", scene_dir / "sub/s.glsl", other / "o.glsl",
                                  dir / "secret.glsl", scene_dir / ".git/config"})
            test::write_file(f, "#version 330 core\n");
        fs::create_symlink("m.glsl", scene_dir / "inner_link.glsl");
        fs::create_symlink("../other/o.glsl", scene_dir / "out_link.glsl");
        fs::create_symlink("../missing.glsl", scene_dir / "dangling.glsl");
        fs::create_symlink(".git/config", scene_dir / "git_link.glsl");
        fs::create_symlink("..", scene_dir / "up");
    }

    // The scene file with rows lambert and file:MODEL, loaded with `dirs` allowed.
    GridScene load(const std::string& model, const std::vector<fs::path>& dirs = {}) const
    {
        test::write_file(scene_dir / "s.json",
                         "{\"objects\": [{\"type\": \"grid\", \"rows\": [\"lambert\", \"file:" +
                             model + "\"], \"sigmas\": [0, 1]}]}");
        return load_scene(scene_dir / "s.json", dirs);
    }

    // The refusal of file:MODEL with the name as written replaced by NAME; "" if it loads.
    std::string refusal(const std::string& model, const std::vector<fs::path>& dirs = {}) const
    {
        try {
            load(model, dirs);
        } catch (const UsageError& e) {
            std::string text = e.what();
            const std::string name = "'file:" + model + "'";
            const size_t at = text.find(name);
            return at == std::string::npos ? text : text.replace(at, name.size(), "NAME");
        }
        return "";
    }
};

} // namespace

TEST_SUITE("scene files' file: models")
{
    TEST_CASE("a scene's file: model is read from the scene's folder, not the working directory")
    {
        const Tree t("scene_models_folder");
        CHECK(t.load("m.glsl").rows[1].user_file == (t.scene_dir / "m.glsl").string());
        CHECK(t.load("sub/s.glsl").rows[1].user_file == (t.scene_dir / "sub/s.glsl").string());
        CHECK(t.load("sub/../m.glsl").rows[1].user_file == (t.scene_dir / "m.glsl").string());
        // A link that stays inside is judged by where it leads, and kept.
        CHECK(t.load("inner_link.glsl").rows[1].user_file ==
              (t.scene_dir / "inner_link.glsl").string());
        CHECK(t.load((t.scene_dir / "m.glsl").string()).rows[1].user_file ==
              (t.scene_dir / "m.glsl").string());
        // A free sphere's material is confined as a row is.
        test::write_file(t.scene_dir / "sphere.json",
                         "{\"objects\": [{\"type\": \"sphere\", \"center\": [0.5, 0.5], "
                         "\"radius\": 0.2, \"material\": {\"model\": \"file:../secret.glsl\"}}]}");
        CHECK_THROWS_AS(load_scene(t.scene_dir / "sphere.json"), UsageError);
    }

    TEST_CASE("a file outside the scene's folder and a missing one get the same refusal")
    {
        const Tree t("scene_models_outside");
        const std::string missing = t.refusal("missing.glsl");
        CAPTURE(missing);
        CHECK(missing == (t.scene_dir / "s.json").string() +
                             ": $.objects[0].rows[1]: NAME: no such shader in the scene's folder "
                             "(links resolved) or an --allow-models folder");
        for (const std::string& model :
             {std::string("../secret.glsl"), std::string("../missing.glsl"),
              (t.dir / "secret.glsl").string(), std::string("/etc/passwd"),
              std::string("/nonexistent/x.glsl"), std::string("out_link.glsl"),
              std::string("dangling.glsl"), std::string("up/secret.glsl"),
              std::string("git_link.glsl"), std::string("../other/o.glsl"),
              std::string("sub/missing.glsl")}) {
            CAPTURE(model);
            CHECK(t.refusal(model) == missing);
        }
    }

    TEST_CASE("--allow-models' folders widen the confinement, links resolved")
    {
        const Tree t("scene_models_allowed");
        CHECK(t.refusal("../other/o.glsl", {t.other}).empty());
        CHECK(t.refusal("out_link.glsl", {t.other}).empty());
        CHECK(t.refusal((t.other / "o.glsl").string(), {t.other}).empty());
        CHECK(t.load("../other/o.glsl", {t.other}).rows[1].user_file ==
              (t.dir / "other/o.glsl").string());
        // Only that folder: the file beside it stays out, with the same refusal as a missing one.
        CHECK(t.refusal("../secret.glsl", {t.other}) == t.refusal("missing.glsl", {t.other}));
        CHECK(!t.refusal("../secret.glsl", {t.other}).empty());
    }

    TEST_CASE("a hidden file or folder is never a scene's model")
    {
        const Tree t("scene_models_hidden");
        CHECK(t.refusal(".git/config") ==
              (t.scene_dir / "s.json").string() +
                  ": $.objects[0].rows[1]: NAME: a hidden file or folder (.git), refused");
        // Through a link inside the folder: refused as one outside is.
        CHECK(t.refusal("git_link.glsl") == t.refusal("missing.glsl"));
    }
}
