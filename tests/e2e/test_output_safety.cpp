// Every output of every command (base/files.h): a full disk or a file size limit is exit 2 and one
// line naming the file and the system's reason, with no partial file, an old file of the same name
// kept byte for byte, and none of the run's other outputs left; a link, a device or a FIFO under
// an output's name is refused before the work and left as it was; "-" is standard output for the
// text reports, and refused for images.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/format.h"
#include "output_safety_support.h"
#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;

using test::names_in;
using test::reason;

namespace {

// A run that failed on writing `failed`: exit 2, that one line, nothing on standard output, and
// every file in `olds` (the failed one, the run's other outputs) as it was: the old bytes where
// there were some, absent where there were none. `dirs` hold nothing else afterwards.
void check_failed_whole(const test::RunResult& r, const fs::path& failed, const std::string& why,
                        const std::map<fs::path, std::string>& olds,
                        const std::vector<fs::path>& dirs)
{
    CHECK(r.exit_code == 2);
    CHECK(r.err == "onlab: cannot write '" + failed.string() + "': " + why + "\n");
    CHECK(r.out.empty()); // check's and albedo's reports on standard output are outputs too
    std::set<fs::path> expected;
    for (const auto& [path, bytes] : olds) {
        CAPTURE(path);
        if (bytes.empty()) {
            CHECK(!fs::exists(path));
        } else {
            CHECK(test::read_file(path) == bytes);
            expected.insert(path);
        }
    }
    for (const fs::path& dir : dirs)
        for (const std::string& name : names_in(dir))
            if (name != ".filler") {
                CAPTURE(name);
                CHECK(expected.count(dir / name) == 1); // no temporary, no partial file
            }
}

// One run of the full-disk table: the command's args (FULL/ and OK/ spelled out), the output that
// lands on the full disk, and the run's other outputs (some with old files, some without).
struct FullDiskCase {
    const char* format;
    std::vector<std::string> args;
    std::string failing;
    std::vector<std::string> others;
};

std::vector<std::string> with_dirs(const std::vector<std::string>& args, const fs::path& full,
                                   const fs::path& ok)
{
    std::vector<std::string> out;
    for (std::string a : args) {
        if (a.rfind("FULL/", 0) == 0)
            a = (full / a.substr(5)).string();
        else if (a.rfind("OK/", 0) == 0)
            a = (ok / a.substr(3)).string();
        out.push_back(a);
    }
    return out;
}

const std::vector<FullDiskCase>& full_disk_cases()
{
    static const std::vector<FullDiskCase> cases = {
        {"png",
         {"render", "--size", "32x24", "--out", "FULL/r.png", "--report", "OK/r.json"},
         "r.png",
         {"r.json"}},
        // The case: an EXR that failed left the JSON written beside it.
        {"exr",
         {"check", "on-simple", "--no-cost", "--image", "FULL/r.exr", "--json", "OK/r.json",
          "--markdown", "OK/r.md"},
         "r.exr",
         {"r.json", "r.md"}},
        {"gif",
         {"render", "--size", "32x24", "--sweep", "sigma=0:1:3", "--out", "FULL/a.gif"},
         "a.gif",
         {}},
        {"json",
         {"render", "--size", "32x24", "--out", "OK/r.png", "--report", "FULL/r.json"},
         "r.json",
         {"r.png"}},
        {"markdown",
         {"albedo", "--models", "lambert", "--sigmas", "0", "--markdown", "FULL/w.md"},
         "w.md",
         {}},
        {"csv", {"plot", "--out", "OK/p.png", "--csv", "FULL/p.csv"}, "p.csv", {"p.png"}},
    };
    return cases;
}

} // namespace

TEST_SUITE("output safety")
{
    TEST_CASE("a full disk, each format: exit 2, one line, no partial file, old files kept")
    {
        const test::TempDir dir("safety_full");
        for (const FullDiskCase& c : full_disk_cases()) {
            CAPTURE(c.format);
            const fs::path full = dir / (std::string(c.format) + "_full"),
                           ok = dir / (std::string(c.format) + "_ok");
            const test::FullDisk disk(full);
            if (!disk.mounted()) {
                const std::string why = "a 64 KiB tmpfs cannot be mounted here (" + disk.why() +
                                        "; it needs root): the full-disk runs are skipped; the "
                                        "file size limit's test below runs the same code "
                                        "everywhere";
                MESSAGE(why);
                return;
            }
            fs::create_directories(ok);
            std::map<fs::path, std::string> olds{{full / c.failing, "old " + c.failing}};
            for (size_t k = 0; k < c.others.size(); ++k) // every other one with an old file
                olds[ok / c.others[k]] = k % 2 == 0 ? "old " + c.others[k] : "";
            for (const auto& [path, bytes] : olds)
                if (!bytes.empty())
                    test::write_file(path, bytes);
            disk.fill();
            const test::RunResult r = test::run_onlab(with_dirs(c.args, full, ok));
            check_failed_whole(r, full / c.failing, reason(ENOSPC), olds, {full, ok});
        }
    }

    TEST_CASE("a file size limit: the output past it fails, the ones staged before it go too")
    {
        // The limit between the sizes of the outputs staged first and the one that fails, so
        // that the first are written whole to their temporaries before the last fails.
        const test::TempDir dir("safety_fsize");
        struct Capped {
            std::vector<std::string> args;
            rlim_t bytes;
            std::string failing;
            std::vector<std::string> others;
        };
        const std::vector<Capped> runs = {
            // a 32x24 PNG is under 4 KiB, its report over
            {{"render", "--size", "32x24", "--out", "r.png", "--report", "r.json"},
             4096,
             "r.json",
             {"r.png"}},
            // the plot's PNG is about 25 KB, its values' CSV over 60 KB
            {{"plot", "--out", "p.png", "--csv", "p.csv"}, 40000, "p.csv", {"p.png"}},
            // the JSON about 28 KB and the Markdown 4 KB, the PNG over 70 KB
            {{"check", "on-simple", "--no-cost", "--json", "c.json", "--markdown", "c.md",
              "--image", "c.png"},
             50000,
             "c.png",
             {"c.json", "c.md"}},
        };
        for (const Capped& c : runs) {
            CAPTURE(c.failing);
            const fs::path run = dir / c.failing.substr(0, 1);
            fs::create_directories(run);
            std::map<fs::path, std::string> olds{{run / c.failing, "old " + c.failing}};
            for (const std::string& other : c.others)
                olds[run / other] = "";
            test::write_file(run / c.failing, "old " + c.failing);
            std::vector<std::string> args = c.args;
            const test::RunResult r = test::run_capped(run, args, c.bytes);
            check_failed_whole(r, c.failing, reason(EFBIG), olds, {run});
        }
    }

    TEST_CASE("links planted under the old temporaries' names are not written through")
    {
        // The attack: .<stem>.tmp<PID><ext> for a range of PIDs, each a link to a victim.
        const test::TempDir dir("safety_planted");
        test::write_file(dir / "victim", "kept");
        fs::create_directories(dir / "out");
        for (int pid = getpid(); pid < getpid() + 400; ++pid)
            for (const char* name : {".r.tmp%d.json", ".r.tmp%d.png"}) {
                fs::create_symlink(dir / "victim", dir / "out" / format_text(name, pid));
            }
        const test::RunResult r =
            test::run_onlab({"render", "--size", "32x24", "--out", (dir / "out/r.png").string(),
                             "--report", (dir / "out/r.json").string()});
        CHECK(r.exit_code == 0);
        CHECK(test::read_file(dir / "victim") == "kept");
        CHECK(nlohmann::json::parse(test::read_file(dir / "out/r.json")).is_object());
        CHECK(names_in(dir / "out").size() == 802); // the 800 links, and the two outputs
    }

    TEST_CASE("a link, a device or a FIFO as an output: one line before the work, left as it was")
    {
        const test::TempDir dir("safety_special");
        test::write_file(dir / "victim", "kept");
        fs::create_symlink(dir / "victim", dir / "link.json");
        fs::create_symlink(dir / "victim", dir / "link.png");
        const std::string link_png = (dir / "link.png").string();
        REQUIRE(mkfifo((dir / "fifo.md").c_str(), 0666) == 0);
        const std::string link = (dir / "link.json").string(), fifo = (dir / "fifo.md").string();
        const std::string null = test::test_null_device(dir.path()),
                          device = null + "': it is a "
                                          "character device, not "
                                          "a regular file";
        struct Refused {
            std::vector<std::string> args;
            std::string line;
        };
        const std::vector<Refused> runs = {
            {{"check", "on-simple", "--json", null}, "cannot write '" + device},
            {{"check", "on-simple", "--markdown", fifo},
             "cannot write '" + fifo + "': it is a FIFO, not a regular file"},
            {{"check", "on-simple", "--json", link},
             "cannot write '" + link + "': it is a symbolic link, not a regular file"},
            {{"render", "--out", (dir / "r.png").string(), "--report", link},
             "cannot write '" + link + "': it is a symbolic link, not a regular file"},
            {{"plot", "--csv", null, "--out", (dir / "p.png").string()}, "cannot write '" + device},
            {{"albedo", "--markdown", fifo},
             "cannot write '" + fifo + "': it is a FIFO, not a regular file"},
            {{"stability", "--json", null}, "cannot write '" + device},
            {{"bench", "--markdown", link},
             "cannot write '" + link + "': it is a symbolic link, not a regular file"},
            {{"lut", "--out", (dir / "t.exr").string(), "--preview", link_png},
             "--preview cannot write '" + link_png +
                 "': it is a symbolic link, not a regular file"},
        };
        for (const Refused& c : runs) {
            CAPTURE(c.args);
            const test::RunResult r = test::run_onlab(c.args);
            CHECK(r.exit_code == 2);
            CHECK(r.err == "onlab: " + c.line + "\n");
            CHECK(r.out.empty());
        }
        struct stat st {};
        REQUIRE(stat(null.c_str(), &st) == 0);
        CHECK(S_ISCHR(st.st_mode));
        CHECK(fs::is_fifo(dir / "fifo.md"));
        CHECK(fs::is_symlink(dir / "link.json"));
        CHECK(test::read_file(dir / "victim") == "kept");
        if (null != "/dev/null")
            fs::remove(null);
        CHECK(names_in(dir.path()) ==
              std::set<std::string>{"fifo.md", "link.json", "link.png", "victim"});
    }

    TEST_CASE("a link among a numbered sequence's names is refused before the first frame")
    {
        const test::TempDir dir("safety_sequence");
        test::write_file(dir / "victim", "kept");
        fs::create_symlink(dir / "victim", dir / "f-2.png");
        const test::RunResult r =
            test::run_onlab({"render", "--size", "32x24", "--sweep", "sigma=0:1:3", "--out",
                             (dir / "f-%d.png").string()});
        CHECK(r.exit_code == 2);
        CHECK(r.err == "onlab: cannot write '" + (dir / "f-2.png").string() +
                           "': it is a symbolic link, not a regular file\n");
        CHECK(names_in(dir.path()) == std::set<std::string>{"f-2.png", "victim"});
    }

    TEST_CASE("'-' is standard output for a report, and the report alone is there")
    {
        const test::TempDir dir("safety_stdout");
        // check prints its Markdown on standard output: --json - puts the JSON there instead,
        // alone, so that it parses; --markdown - puts the Markdown there once.
        const test::RunResult json = test::run_onlab({"check", "on-simple", "--no-cost", "--json",
                                                      "-", "--markdown", (dir / "c.md").string()});
        CHECK(json.exit_code == 0);
        CHECK(nlohmann::json::parse(json.out).contains("closest"));
        const std::string markdown = test::read_file(dir / "c.md");
        CHECK(json.out.find(markdown.substr(0, 40)) == std::string::npos);
        const test::RunResult md =
            test::run_onlab({"check", "on-simple", "--no-cost", "--markdown", "-"});
        CHECK(md.exit_code == 0);
        CHECK(md.out == markdown); // once, as the file has it
        CHECK(names_in(dir.path()) == std::set<std::string>{"c.md"});

        const test::RunResult plot =
            test::run_onlab({"plot", "--out", (dir / "p.png").string(), "--csv", "-"});
        CHECK(plot.exit_code == 0);
        CHECK(plot.out.rfind("model,sigma,", 0) == 0);
        CHECK(fs::exists(dir / "p.png"));
        const test::RunResult report = test::run_onlab(
            {"render", "--size", "32x24", "--out", (dir / "r.png").string(), "--report", "-"});
        CHECK(report.exit_code == 0);
        CHECK(nlohmann::json::parse(report.out).is_object());
        // albedo prints its CSV on standard output: --markdown - puts the table there instead.
        const test::RunResult albedo =
            test::run_onlab({"albedo", "--models", "lambert", "--sigmas", "0", "--markdown", "-"});
        CHECK(albedo.exit_code == 0);
        CHECK(albedo.out.rfind("White furnace", 0) == 0);
        CHECK(albedo.out.find("model,sigma,rho") == std::string::npos);
    }

    TEST_CASE("'-' twice, '-' for an image, or two outputs of one name: one line before the work")
    {
        const test::TempDir dir("safety_refused");
        const std::string a = (dir / "a.json").string();
        struct Refused {
            std::vector<std::string> args;
            std::string line;
        };
        const std::string image = "'-': an image is written to a file, not to standard output";
        const std::vector<Refused> runs = {
            {{"check", "on-simple", "--json", "-", "--markdown", "-"},
             "--markdown and --json both '-': standard output takes one of them"},
            {{"check", "on-simple", "--json", a, "--markdown", a},
             "--markdown and --json both '" + a + "': each output needs a file of its own"},
            {{"check", "on-simple", "--image", "-"}, "--image " + image},
            {{"render", "--out", "-"}, "--out " + image},
            {{"render", "--sweep", "sigma=0:1:3", "--out", "-"}, "--out " + image},
            {{"plot", "--out", "-"}, "--out " + image},
            {{"lut", "--out", "-"}, "--out " + image},
            {{"lut", "--out", (dir / "t.exr").string(), "--preview", "-"}, "--preview " + image},
            {{"window", "--frames", "1", "--screenshot", "-"}, "--screenshot " + image},
        };
        for (const Refused& c : runs) {
            CAPTURE(c.args);
            const test::RunResult r = test::run_onlab(c.args);
            CHECK(r.exit_code == 2);
            CHECK(r.err == "onlab: " + c.line + "\n");
            CHECK(r.out.empty());
        }
        CHECK(fs::is_empty(dir.path()));
    }

    TEST_CASE("standard output on a full disk (/dev/full): exit 2, one line, no file written")
    {
        const test::TempDir dir("safety_dev_full");
        const test::RunResult r =
            test::run_onlab_in(dir.path(), {"plot", "--out", "p.png", "--csv", "-"}, ONLAB_EXE, "");
        CHECK(r.exit_code == 0); // the baseline: run_onlab_in's own redirection
        fs::remove(dir / "p.png");
        const int status = std::system(("cd '" + dir.path().string() + "' && " + ONLAB_EXE +
                                        " plot --out p.png --csv - >/dev/full 2>err")
                                           .c_str());
        CHECK(WEXITSTATUS(status) == 2);
        CHECK(test::read_file(dir / "err") ==
              "onlab: cannot write standard output: " + reason(ENOSPC) + "\n");
        CHECK(names_in(dir.path()) == std::set<std::string>{"err"}); // no p.png
    }
}
