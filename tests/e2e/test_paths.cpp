// Where onlab reads its own files from: a binary in the build tree the source tree's glsl/,
// scenes/ and docs/data/ (never a copy), an installed one its share/onlab/; and a scene named on
// the command line: the path as given, a bare name from onlab's scenes, or why it cannot be read.
#include <doctest/doctest.h>


#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// Exit code 2, exactly the one line "onlab: `message`", nothing on stdout.
void check_refused(const test::RunResult& r, const std::string& message)
{
    CAPTURE(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err == "onlab: " + message + "\n");
    CHECK(r.out.empty());
}

// Directories planted where a build used to copy glsl/, scenes/ and data/, removed at scope
// exit. Each holds a marker, so that one left by a killed run is not taken for a build's copy.
class Planted {
  public:
    explicit Planted(std::vector<fs::path> dirs) : dirs_(std::move(dirs))
    {
        for (const fs::path& d : dirs_) {
            if (fs::exists(d / kMarker))
                fs::remove_all(d);
            REQUIRE_MESSAGE(!fs::exists(d), d << " exists: the build tree holds a copy");
            fs::create_directories(d);
            std::ofstream(d / kMarker) << "planted by tests/e2e/test_paths.cpp\n";
        }
    }
    ~Planted()
    {
        std::error_code ec;
        for (const fs::path& d : dirs_)
            fs::remove_all(d, ec);
    }

  private:
    static constexpr const char* kMarker = ".planted-by-test";
    std::vector<fs::path> dirs_;
};

const std::string kSource = ONLAB_SOURCE_DIR;

} // namespace

TEST_SUITE("paths")
{
    TEST_CASE(
        "a build-tree onlab reads the source tree's glsl, scenes and error table, never a copy")
    {
        const test::RunResult version = test::run_onlab({"--version"});
        REQUIRE(version.exit_code == 0);
        const std::vector<std::string> lines = test::lines_of(version.out);
        REQUIRE(lines.size() >= 4);
        CHECK(lines[1] == "  glsl: " + kSource + "/glsl");
        CHECK(lines[2] == "  scenes: " + kSource + "/scenes");
        CHECK(lines[3] == "  error table: " + kSource + "/docs/data/error-budget.json");

        // Broken copies where a build once put them: a binary that read any of them would fail.
        // The EGL run of this suite, in parallel, leaves the planting to the OSMesa run.
        const char* platform = std::getenv("ONLAB_PLATFORM");
        if (platform && std::string(platform) == "egl")
            return;
        const fs::path build = ONLAB_BUILD_DIR;
        const Planted planted({build / "glsl", build / "scenes", build / "data"});
        fs::copy(test::glsl_dir(), build / "glsl", fs::copy_options::recursive);
        std::ofstream(build / "glsl/brdf/oren_nayar.glsl", std::ios::app) << "this is not glsl;\n";
        std::ofstream(build / "scenes/moon.json") << "{ not a scene";
        std::ofstream(build / "data/error-budget.json") << "{ not a table";

        const test::TempDir dir("paths_source");
        const test::RunResult ok =
            test::run_onlab({"render", "--size", "96x54", "--scene", "moon.json", "--max-error",
                             "0.05", "--out", (dir / "x.png").string()});
        CHECK_MESSAGE(ok.exit_code == 0, ok.err);
        CHECK(fs::exists(dir / "x.png"));

        // The same broken files, named: each is noticed, so the run above read none of them.
        const std::string out = (dir / "y.png").string();
        const test::RunResult glsl = test::run_onlab(
            {"render", "--size", "96x54", "--glsl-dir", (build / "glsl").string(), "--out", out});
        CHECK(glsl.exit_code == 2);
        CHECK(glsl.err.rfind("onlab: glsl/brdf/oren_nayar.glsl:", 0) == 0);
        const test::RunResult scene =
            test::run_onlab({"render", "--scene", (build / "scenes/moon.json").string()});
        CHECK(scene.exit_code == 2);
        CHECK(scene.err.find("moon.json: not valid JSON") != std::string::npos);
        const test::RunResult table =
            test::run_onlab({"render", "--max-error", "0.05", "--error-table",
                             (build / "data/error-budget.json").string(), "--out", out});
        CHECK(table.exit_code == 2);
        CHECK(table.err.find("error-budget.json") != std::string::npos);
        CHECK_FALSE(fs::exists(out));
    }

    TEST_CASE("--scene NAME: the working directory's file first, else onlab's own scenes")
    {
        const test::TempDir dir("paths_bare");
        const auto spheres = [&] {
            const test::RunResult r =
                test::run_onlab_in(dir.path(), {"render", "--size", "96x54", "--scene", "moon.json",
                                                "--report", "r.json", "--out", "x.png"});
            REQUIRE_MESSAGE(r.exit_code == 0, r.err);
            return json::parse(test::read_file(dir / "r.json"))["spheres"].get<int>();
        };
        CHECK(spheres() == 2); // scenes/moon.json: one row of two sigmas
        // A moon.json of the user's own, here, is the one read.
        std::ofstream(dir / "moon.json")
            << R"({"objects": [{"type": "sphere", "center": [0.5, 0.5], "radius": 0.3,
                                "material": {"model": "lambert"}}]})";
        CHECK(spheres() == 1);
        // A path with a directory part is only that path.
        check_refused(test::run_onlab_in(dir.path(), {"render", "--scene", "./default.json"}),
                      "cannot read scene './default.json': no such file");
    }

    TEST_CASE("render --scene says why a scene cannot be read: missing, a directory, unreadable")
    {
        const test::TempDir dir("paths_unreadable");
        const std::string out = (dir / "x.png").string();
        const auto render = [&](const std::string& scene) {
            return test::run_onlab({"render", "--scene", scene, "--out", out});
        };
        check_refused(render(kSource + "/scenes"),
                      "cannot read scene '" + kSource +
                          "/scenes': it is a directory (a scene is one .json file, such as '" +
                          kSource + "/scenes/default.json')");
        fs::create_directories(dir / "empty");
        check_refused(render((dir / "empty").string()),
                      "cannot read scene '" + (dir / "empty").string() +
                          "': it is a directory (a scene is one .json file)");
        check_refused(render((dir / "none.json").string()),
                      "cannot read scene '" + (dir / "none.json").string() + "': no such file");
        check_refused(render("none.json"), "cannot read scene 'none.json': no such file, here or "
                                           "in " +
                                               kSource + "/scenes");
        check_refused(render("mon.json"), "cannot read scene 'mon.json': no such file, here or "
                                          "in " +
                                              kSource + "/scenes (did you mean 'moon.json'?)");
        // A read that fails after the open (EIO): the file's fault, one line.
        check_refused(render("/proc/self/mem"),
                      "cannot read scene '/proc/self/mem': a read error (Input/output error)");

        // Unreadable: as root only another user is refused, so run as nobody where setpriv is.
        const fs::path locked = dir / "locked.json";
        fs::copy_file(test::source_dir() / "scenes/moon.json", locked);
        fs::permissions(locked, fs::perms::none);
        const std::optional<std::string> prefix = test::unprivileged_prefix();
        if (!prefix) {
            MESSAGE("root without setpriv: the permission case is not run");
            return;
        }
        check_refused(test::run_onlab_in(dir.path(),
                                         {"render", "--scene", "locked.json", "--out", "y.png"},
                                         ONLAB_EXE, *prefix),
                      "cannot read scene 'locked.json': Permission denied");
        CHECK_FALSE(fs::exists(out));
        CHECK_FALSE(fs::exists(dir / "y.png"));
    }

    TEST_CASE("cmake --install: the installed onlab finds its shaders, scenes and table anywhere")
    {
        const test::TempDir dir("install");
        const std::string prefix = (dir / "prefix").string();
        const std::string cmd = "cmake --install '" ONLAB_BUILD_DIR "' --prefix '" + prefix +
                                "' > '" + (dir / "log").string() + "' 2>&1";
        REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, test::read_file(dir / "log"));
        const fs::path exe = fs::path(prefix) / "bin/onlab";
        REQUIRE(fs::exists(exe));
        // From another working directory: the paths it reports are the installed ones, and a
        // bare scene name is one of its installed scenes.
        const fs::path work = dir / "work";
        fs::create_directories(work);
        const test::RunResult version = test::run_onlab_in(work, {"--version"}, exe.string());
        CAPTURE(version.out);
        CHECK(version.out.find("glsl: " + prefix + "/share/onlab/glsl\n") != std::string::npos);
        CHECK(version.out.find("scenes: " + prefix + "/share/onlab/scenes\n") != std::string::npos);
        CHECK(version.out.find("error table: " + prefix +
                               "/share/onlab/data/error-budget.json\n") != std::string::npos);
        const test::RunResult r =
            test::run_onlab_in(work,
                               {"render", "--size", "160x90", "--max-error", "0.05", "--scene",
                                "moon.json", "--out", (dir / "x.png").string()},
                               exe.string());
        CHECK_MESSAGE(r.exit_code == 0, r.err);
        CHECK(fs::file_size(dir / "x.png") > 0);
        check_refused(test::run_onlab_in(work, {"render", "--scene", "mon.json"}, exe.string()),
                      "cannot read scene 'mon.json': no such file, here or in " + prefix +
                          "/share/onlab/scenes (did you mean 'moon.json'?)");
    }
}
