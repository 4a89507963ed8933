// Bad input, tried systematically: every subcommand fed a table of bad arguments and stdin gets
// exit code 2, one line naming the problem, no crash, and no file left behind.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include <OpenImageIO/imagebuf.h>

#include "support.h"

using namespace onlab;
namespace fs = std::filesystem;

TEST_SUITE("bad_input")
{
    TEST_CASE("a table of bad arguments and stdin: exit 2, one line, no crash, no file")
    {
        const test::TempDir dir("bad_table");
        const std::string out = (dir / "out").string();
        std::string binary(4096, '\0');
        for (size_t i = 0; i < binary.size(); ++i)
            binary[i] = char((i * 7919 + 13) % 256);
        const std::string header = "theta_i,theta_r,phi,sigma,rho\n";
        struct Case {
            std::vector<std::string> args;
            std::string input;
        };
        const std::vector<Case> cases = {
            {{"render", "--size"}, ""},
            {{"render", "--size", "abc", "--out", out + ".png"}, ""},
            {{"render", "--size", "-5x5", "--out", out + ".png"}, ""},
            {{"render", "--size", "1e9x1", "--out", out + ".png"}, ""},
            {{"render", "--rho", "nan", "--out", out + ".png"}, ""},
            {{"render", "--rho", "inf", "--out", out + ".png"}, ""},
            {{"render", "--sigmas", "0,-1", "--out", out + ".png"}, ""},
            {{"render", "--sigmas", "", "--out", out + ".png"}, ""},
            {{"render", "--light", "45,nan", "--out", out + ".png"}, ""},
            {{"render", "--models", "", "--out", out + ".png"}, ""},
            {{"render", "--models", "lambert,,on-full", "--out", out + ".png"}, ""},
            {{"render", "--lut-size", "1", "--out", out + ".png"}, ""},
            {{"render", "--out", "/nonexistent/dir/x.png"}, ""},
            {{"render", "--out", out + ".tiff"}, ""},
            {{"render", "--platform", "vulkan", "--out", out + ".png"}, ""},
            {{"render", "--scene", out + ".missing.json", "--out", out + ".png"}, ""},
            {{"render", "--scene", ONLAB_SOURCE_DIR "/scenes", "--out", out + ".png"}, ""},
            {{"render", "--scene", "/proc/self/mem", "--out", out + ".png"}, ""},
            {{"render", "--scene", "no-such-scene.json", "--out", out + ".png"}, ""},
            {{"render", "--sigma", "0.5", "--out", out + ".png"}, ""},
            {{"render", "--sigmas", "0,2e6", "--out", out + ".png"}, ""},
            {{"render", "--max-error", "0.05", "--models", "lambert", "--out", out + ".tiff"}, ""},
            {{"window", "--screenshot", out + ".exr", "--frames", "2"}, ""},
            {{"render", "--difference", "0,", "--out", out + ".png"}, ""},
            {{"render", "--difference", "4", "--out", out + ".png"}, ""},
            {{"render", "--scene", ONLAB_SOURCE_DIR "/scenes/lambert.json", "--difference", "0",
              "--out", out + ".png"},
             ""},
            {{"eval"}, ""},
            {{"eval"}, binary},
            {{"eval"}, header + std::string(1 << 20, '1') + "\n"},
            {{"eval"}, header + "0,0,0\n"},
            {{"eval"}, header + "0,0,0,0.5,1,2\n"},
            {{"eval"}, header + "0,0,0,0.5,\n"},
            {{"eval"}, header + "0x10,0,0,0.5,1\n"},
            {{"eval"}, header + "+-0.5,0,0,0.5,1\n"},
            {{"eval"}, header + "0,0,0,0.5,\x1b[31m1\n"},
            {{"eval"}, header + "30,60,0,0.5,1\n"},
            {{"eval"}, header + "0,0,90,0.5,1\n"},
            {{"eval"}, header + "0,0,0,1e20,1\n"},
            {{"eval", "--lut-size", "1"}, header},
            {{"eval", "--backend"}, header},
            {{"eval", "--lut-size", "-3"}, header},
            {{"compare", "--reference", "nope"}, ""},
            {{"compare", "--backend", "cuda"}, ""},
            {{"stability", "--json", "/nonexistent/x.json"}, ""},
            {{"bench", "--size", "0x0"}, ""},
            {{"bench", "--frames", "abc"}, ""},
            {{"bench", "--samples", "1000"}, ""},
            {{"lut", "--size", "9000", "--out", out + ".exr"}, ""},
            {{"lut", "--size", "-1", "--out", out + ".exr"}, ""},
            {{"lut", "--out", "/nonexistent/x.exr"}, ""},
            {{"window", "--frames", "abc"}, ""},
            {{"window", "--resize", "0x0", "--frames", "2"}, ""},
            {{"albedo", "--angles", "1.6"}, ""},
            {{"albedo", "--angles", "0,,1"}, ""},
            {{"albedo", "--sigmas", "inf"}, ""},
            {{"albedo", "--rho", "-0.5"}, ""},
            {{"albedo", "--models", "eon,nope"}, ""},
            {{"albedo", "--markdown", "/nonexistent/x.md"}, ""},
            {{"albedo", "--roughness", "0.95"}, ""},
            {{"albedo", "--sigmas", "0,1", "--roughness", "0.5"}, ""},
            {{"render", "--sigmas", "0,1", "--roughness", "0.5"}, ""},
            {{"plot", "--sigmas", "0.5", "--roughness", "0.5"}, ""},
            {{"render", "--roughness", "-0.1"}, ""},
            {{"render", "--sweep", "light-theta=0:85:x"}, ""},
            {{"render", "--sweep", "sigma=0:1:3", "--out", "x.png"}, ""},
            {{"render", "--sweep", "light-phi=0:360:500", "--out", out + ".gif"}, ""},
            {{"plot", "--kind", "bar"}, ""},
            {{"plot", "--theta-i", "95"}, ""},
            {{"plot", "--view", "-5"}, ""},
            {{"plot", "--models", "nope"}, ""},
            {{"plot", "--sigmas", "-1"}, ""},
            {{"plot", "--roughness", "1"}, ""},
            {{"plot", "--rho", "2"}, ""},
            {{"plot", "--size", "100x100"}, ""},
            {{"plot", "--out", "x.jpg"}, ""},
            {{"plot", "--out", "/nonexistent/p.png"}, ""},
            {{"plot", "--csv", "/nonexistent/p.csv"}, ""},
            {{"truth"}, ""},
            {{"truth"}, binary},
            {{"truth"}, header + "0,2,0,0.5,1\n"},
            {{"truth"}, header + "-0.1,0,0,0.5,1\n"},
            {{"truth"}, header + "0,0,0,-1,1\n"},
            {{"truth"}, header + "0,0,0,0.5,1.5\n"},
            {{"truth"}, header + "0,0,nan,0.5,1\n"},
            {{"truth", "--samples", "1"}, header},
            {{"truth", "--samples", "1e12"}, header},
            {{"truth", "--seed", "-1"}, header},
            {{"truth", "--seed", "1.5"}, header},
            {{"truth", "--threads", "0"}, header},
            {{"truth", "--slope-density", "uniform"}, header},
            {{"nosuchcommand"}, ""},
            {{"--sigma"}, ""},
            {{"--version", "extra"}, ""},
        };
        for (const Case& c : cases) {
            std::string joined;
            for (const auto& a : c.args)
                joined += a + " ";
            CAPTURE(joined);
            const test::RunResult r = test::run_onlab(c.args, c.input);
            CAPTURE(r.err);
            CHECK(r.exit_code == 2);
            CHECK(r.exit_code < 128); // no crash
            CHECK(test::lines_of(r.err).size() == 1);
            CHECK(r.out.empty());
            // The line names the problem: an option or value given, or where stdin went wrong.
            const bool reads_stdin = c.args[0] == "eval" || c.args[0] == "truth";
            bool named = reads_stdin && r.err.find("stdin") != std::string::npos;
            for (size_t a = c.args.size() > 1 ? 1 : 0; a < c.args.size(); ++a)
                named = named || (!c.args[a].empty() && r.err.find(c.args[a]) != std::string::npos);
            CHECK_MESSAGE(named, "the message names none of the arguments");
            for (const char ch : r.err) // control characters from the input come escaped
                CHECK((static_cast<unsigned char>(ch) >= 0x20 || ch == '\n'));
        }
        CHECK(fs::is_empty(dir.path())); // nothing left behind, temporaries included
    }

    TEST_CASE("a render killed mid-write leaves the old file whole, or the new one whole")
    {
        const test::TempDir dir("kill");
        const fs::path out = dir / "x.exr";
        std::ofstream(out) << "the old file";
        const std::string cmd = "cd '" + dir.path().string() +
                                "' && exec '" ONLAB_EXE
                                "' render --size 3840x2160 --out x.exr 2>/dev/null";
        const pid_t pid = fork();
        REQUIRE(pid >= 0);
        if (pid == 0) {
            execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        // Kill it as soon as its temporary file appears: mid-write.
        bool saw_temporary = false;
        for (int i = 0; i < 6000 && !saw_temporary; ++i) {
            for (const auto& e : fs::directory_iterator(dir.path()))
                if (e.path().filename().string().rfind(".x.tmp", 0) == 0)
                    saw_temporary = true;
            if (!saw_temporary)
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        kill(pid, SIGKILL);
        int status = 0;
        waitpid(pid, &status, 0);
        MESSAGE("temporary seen before the kill: " << saw_temporary);
        const std::string now = test::read_file(out);
        if (now != "the old file") { // it finished first: then the new file is whole
            OIIO::ImageBuf img(out.string());
            CHECK(img.read());
            CHECK(img.spec().width == 3840);
        }
    }
}
