// base/files.h: an output is written whole or not at all, to a temporary that nobody could have
// planted a link under, and never over anything but a regular file. A write that fails (a full
// disk, a file size limit) is one line naming the path and the system's reason, with no partial
// file and the old file of the same name as it was.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "base/errors.h"
#include "base/fd.h"
#include "base/files.h"
#include "support.h"
#include "usage_error.h"

using onlab::test::usage_error;

using namespace onlab;
namespace fs = std::filesystem;

namespace {

std::string reason(int error) { return std::generic_category().message(error); }

std::vector<std::string> names_in(const fs::path& dir)
{
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        names.insert(e.path().filename().string());
    return {names.begin(), names.end()};
}

// What f() throws as a UsageError, run in a child with writes to files capped at `bytes`
// (RLIMIT_FSIZE) and SIGXFSZ ignored, so that a write past the cap fails with EFBIG: a fault in
// the same code path as a full disk's, which any user can inject.
template <typename F> std::string refused_past_file_size(rlim_t bytes, F&& f)
{
    return test::said_in_child([&] {
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit cap{};
        getrlimit(RLIMIT_FSIZE, &cap);
        cap.rlim_cur = bytes; // the soft limit: the coverage build lifts it to write its counters
        if (setrlimit(RLIMIT_FSIZE, &cap) != 0)
            return std::string("setrlimit failed");
        return usage_error(f);
    });
}

// A character device to refuse: a null device made in `dir` where mknod is allowed (root), else
// /dev/null itself (which a user who is not root cannot replace, refused or not).
fs::path test_null_device(const fs::path& dir)
{
    const fs::path own = dir / "null";
    return ::mknod(own.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0 ? own : fs::path("/dev/null");
}

} // namespace

TEST_SUITE("files")
{
    TEST_CASE("write_text_file writes the text under the name, and no temporary beside it")
    {
        const test::TempDir dir("files_write");
        write_text_file(dir / "a.txt", "one\ntwo\n");
        CHECK(test::read_file(dir / "a.txt") == "one\ntwo\n");
        CHECK(names_in(dir.path()) == std::vector<std::string>{"a.txt"});
        write_text_file(dir / "a.txt", "three\n"); // an old file is replaced whole
        CHECK(test::read_file(dir / "a.txt") == "three\n");
        CHECK(names_in(dir.path()) == std::vector<std::string>{"a.txt"});
    }

    TEST_CASE("a new output gets 0666 less the umask, as fopen gave it before")
    {
        const test::TempDir dir("files_mode");
        const mode_t old = umask(027);
        write_text_file(dir / "a.txt", "x");
        umask(old);
        struct stat st {};
        REQUIRE(stat((dir / "a.txt").c_str(), &st) == 0);
        CHECK((st.st_mode & 07777) == 0640);
    }

    TEST_CASE("a link planted under the old temporary's name is never written through")
    {
        // Before, the temporary was .<stem>.tmp<PID><ext>, opened with fopen("wb"): a link
        // committed under it for this PID sent the write to the link's target.
        const test::TempDir dir("files_planted");
        test::write_file(dir / "victim", "kept");
        const fs::path path = dir / "a.json";
        for (int pid = getpid() - 2; pid <= getpid() + 2; ++pid)
            fs::create_symlink(dir / "victim", dir / (".a.tmp" + std::to_string(pid) + ".json"));
        write_text_file(path, "{}");
        CHECK(test::read_file(dir / "victim") == "kept");
        CHECK(test::read_file(path) == "{}");
    }

    TEST_CASE("temporaries are new files beside the target, under names drawn at random")
    {
        const test::TempDir dir("files_names");
        std::set<std::string> names;
        for (int k = 0; k < 64; ++k) {
            fs::path name;
            const UniqueFd fd(create_temporary(dir / "out.png", name));
            CHECK(fd.fd >= 0);
            CHECK(name.parent_path() == dir.path());
            const std::string leaf = name.filename().string();
            CHECK(leaf.rfind(".out.png.", 0) == 0);
            CHECK(leaf.size() == std::string(".out.png.").size() + 12 + 4);
            names.insert(leaf);
        }
        CHECK(names.size() == 64); // none drawn twice: 60 random bits each
        // A target's name too long to add to: the temporary's is cut to stay within NAME_MAX.
        fs::path name;
        const UniqueFd fd(create_temporary(dir / std::string(250, 'n'), name));
        CHECK(fd.fd >= 0);
    }

    TEST_CASE("create_temporary never opens a link planted under the name it draws")
    {
        // The names drawn are made known here, and links planted under the first ones: one to a
        // file that must stay as it was, one dangling whose target must not be made.
        const test::TempDir dir("files_excl");
        test::write_file(dir / "victim", "kept");
        fs::create_symlink(dir / "victim", dir / ".out.json.aaaa.tmp");
        fs::create_symlink(dir / "missing", dir / ".out.json.bbbb.tmp");
        std::vector<std::string> drawn = {"aaaa", "bbbb", "cccc"};
        size_t next = 0;
        fs::path name;
        {
            const UniqueFd fd(
                create_temporary(dir / "out.json", name, [&] { return drawn.at(next++); }));
            REQUIRE(fd.fd >= 0);
            write_checked(fd.fd, "new", name);
        }
        CHECK(next == 3); // both links skipped: drawn again
        CHECK(name == dir / ".out.json.cccc.tmp");
        CHECK(!fs::is_symlink(name));
        CHECK(test::read_file(name) == "new");
        CHECK(test::read_file(dir / "victim") == "kept");
        CHECK(!fs::exists(dir / "missing"));
        // A name that is always taken: one line after a bounded number of draws.
        next = 0;
        const std::string why = usage_error(
            [&] { create_temporary(dir / "out.json", name, [&] { return std::string("aaaa"); }); });
        CHECK(why.find("every temporary name drawn beside it was taken") != std::string::npos);
        CHECK(test::read_file(dir / "victim") == "kept");
    }

    TEST_CASE("a target that is a link, dangling or not, is refused and left as it was")
    {
        const test::TempDir dir("files_link_target");
        test::write_file(dir / "victim", "kept");
        fs::create_symlink(dir / "victim", dir / "a.json");
        fs::create_symlink(dir / "missing", dir / "b.json");
        for (const char* name : {"a.json", "b.json"}) {
            CAPTURE(name);
            CHECK(usage_error([&] { write_text_file(dir / name, "{}"); }) ==
                  "cannot write '" + (dir / name).string() +
                      "': it is a symbolic link, not a regular file");
            CHECK(fs::is_symlink(dir / name));
        }
        CHECK(test::read_file(dir / "victim") == "kept");
        CHECK(!fs::exists(dir / "missing"));
        CHECK(names_in(dir.path()) == std::vector<std::string>{"a.json", "b.json", "victim"});
    }

    TEST_CASE("a device, a FIFO or a socket as the target is refused, never replaced or opened")
    {
        const test::TempDir dir("files_special");
        // A null device of the test's own where it may make one (root): were the refusal ever
        // lost, the rename would replace that one, not the machine's /dev/null.
        const fs::path device = test_null_device(dir.path());
        CHECK(usage_error([&] { check_output_path(device); }) ==
              "cannot write '" + device.string() +
                  "': it is a character device, not a regular file");
        CHECK(usage_error([&] { write_text_file(device, "x"); }) ==
              "cannot write '" + device.string() +
                  "': it is a character device, not a regular file");
        struct stat st {};
        REQUIRE(stat(device.c_str(), &st) == 0);
        CHECK(S_ISCHR(st.st_mode));
        if (device != "/dev/null")
            fs::remove(device);

        REQUIRE(mkfifo((dir / "fifo").c_str(), 0666) == 0);
        // Were the FIFO opened for writing, this would block with no reader: it is not opened.
        CHECK(usage_error([&] { write_text_file(dir / "fifo", "x"); }) ==
              "cannot write '" + (dir / "fifo").string() + "': it is a FIFO, not a regular file");
        CHECK(fs::is_fifo(dir / "fifo"));

        const int s = socket(AF_UNIX, SOCK_STREAM, 0);
        sockaddr_un address{};
        address.sun_family = AF_UNIX;
        const std::string socket_path = (dir / "socket").string();
        REQUIRE(socket_path.size() < sizeof address.sun_path);
        std::strcpy(address.sun_path, socket_path.c_str());
        REQUIRE(bind(s, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
        CHECK(usage_error([&] { write_text_file(dir / "socket", "x"); }) ==
              "cannot write '" + socket_path + "': it is a socket, not a regular file");
        CHECK(fs::is_socket(dir / "socket"));
        close(s);

        fs::create_directory(dir / "d");
        CHECK(usage_error([&] { write_text_file(dir / "d", "x"); }) ==
              "cannot write '" + (dir / "d").string() + "': it is a directory");
        CHECK(names_in(dir.path()) == std::vector<std::string>{"d", "fifo", "socket"});
    }

    TEST_CASE("a folder that does not exist or is a file is refused before writing")
    {
        const test::TempDir dir("files_folder");
        CHECK(usage_error([&] { write_text_file(dir / "no" / "a.txt", "text"); }) ==
              "cannot write '" + (dir / "no" / "a.txt").string() + "': directory '" +
                  (dir / "no").string() + "' does not exist");
        test::write_file(dir / "f", "a file");
        CHECK(usage_error([&] { write_text_file(dir / "f" / "a.txt", "text"); }) ==
              "cannot write '" + (dir / "f" / "a.txt").string() + "': directory '" +
                  (dir / "f").string() + "' does not exist");
        CHECK(test::read_file(dir / "f") == "a file");
    }

    TEST_CASE("'-' is standard output: written there, flushed, and its failure is one line")
    {
        CHECK_NOTHROW(check_output_path("-"));
        CHECK(usage_error([] { check_not_standard_output("-"); }) ==
              "'-': an image is written to a file, not to standard output");
        const test::TempDir dir("files_stdout");
        const fs::path out = dir / "stdout";
        CHECK(test::said_in_child([&] {
                  const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
                  dup2(fd, 1);
                  write_text_file("-", "report\n");
                  return std::string("done");
              }) == "done");
        CHECK(test::read_file(out) == "report\n");
        CHECK(names_in(dir.path()) == std::vector<std::string>{"stdout"}); // no file named "-"
        // A full disk behind the redirection (/dev/full): one line, the system's reason.
        CHECK(test::said_in_child([] {
                  const int fd = ::open("/dev/full", O_WRONLY);
                  dup2(fd, 1);
                  return usage_error([] { write_text_file("-", "report\n"); });
              }) == "cannot write standard output: " + reason(ENOSPC));
    }

    TEST_CASE("write_checked says why a write failed: /dev/full")
    {
        const UniqueFd fd(::open("/dev/full", O_WRONLY | O_CLOEXEC));
        REQUIRE(fd.fd >= 0);
        CHECK(usage_error([&] { write_checked(fd.fd, "bytes", "/dev/full"); }) ==
              "cannot write '/dev/full': " + reason(ENOSPC));
    }

    TEST_CASE("a write cut short by a file size limit: one line, no partial file, old file kept")
    {
        const test::TempDir dir("files_fsize");
        test::write_file(dir / "a.json", "old bytes");
        const std::string big(64 * 1024, 'x');
        CHECK(refused_past_file_size(4096, [&] { write_text_file(dir / "a.json", big); }) ==
              "cannot write '" + (dir / "a.json").string() + "': " + reason(EFBIG));
        CHECK(test::read_file(dir / "a.json") == "old bytes");
        CHECK(names_in(dir.path()) == std::vector<std::string>{"a.json"});
    }

    TEST_CASE("a temporary that cannot be created is one line with the reason, nothing left")
    {
#if defined(__SANITIZE_ADDRESS__)
        // UBSan's type checks of the exception caught need descriptors of their own.
        MESSAGE("skipped in a sanitizer build: its runtime cannot work with no descriptor left");
        return;
#endif
        const test::TempDir dir("files_emfile");
        const fs::path path = dir / "a.txt";
        CHECK(test::said_in_child([&] {
                  rlimit old{};
                  getrlimit(RLIMIT_NOFILE, &old);
                  const rlimit none{0, old.rlim_max}; // no descriptor left to open
                  setrlimit(RLIMIT_NOFILE, &none);
                  const std::string said = usage_error([&] { write_text_file(path, "text"); });
                  setrlimit(RLIMIT_NOFILE, &old); // the coverage build's counters need some
                  return said;
              }) == "cannot write '" + path.string() + "': " + reason(EMFILE));
        CHECK(names_in(dir.path()).empty());
    }

    TEST_CASE("Outputs: one output that fails leaves none of the others, old files kept")
    {
        const test::TempDir dir("files_outputs");
        test::write_file(dir / "a.json", "old a");
        {
            Outputs outputs;
            outputs.stage(dir / "a.json", "new a");
            outputs.stage(dir / "b.md", "new b");
            CHECK(names_in(dir.path()).size() == 3); // a.json and two temporaries
            CHECK(usage_error([&] { outputs.stage(dir / "no" / "c.csv", "c"); }) ==
                  "cannot write '" + (dir / "no" / "c.csv").string() + "': directory '" +
                      (dir / "no").string() + "' does not exist");
        } // never committed: the temporaries go
        CHECK(test::read_file(dir / "a.json") == "old a");
        CHECK(names_in(dir.path()) == std::vector<std::string>{"a.json"});

        Outputs outputs;
        outputs.stage(dir / "a.json", "new a");
        outputs.stage(dir / "b.md", "new b");
        outputs.commit();
        CHECK(test::read_file(dir / "a.json") == "new a");
        CHECK(test::read_file(dir / "b.md") == "new b");
        CHECK(names_in(dir.path()) == std::vector<std::string>{"a.json", "b.md"});
    }

    TEST_CASE("Outputs: a name taken by a link after staging fails the commit whole")
    {
        const test::TempDir dir("files_commit_link");
        test::write_file(dir / "victim", "kept");
        {
            Outputs outputs;
            outputs.stage(dir / "a.json", "a");
            outputs.stage(dir / "b.json", "b");
            fs::create_symlink(dir / "victim", dir / "b.json");
            CHECK(usage_error([&] { outputs.commit(); }) ==
                  "cannot write '" + (dir / "b.json").string() +
                      "': it is a symbolic link, not a regular file");
        }
        CHECK(test::read_file(dir / "victim") == "kept");
        CHECK(fs::is_symlink(dir / "b.json"));
        CHECK(names_in(dir.path()) == std::vector<std::string>{"b.json", "victim"}); // no a.json
    }

    TEST_CASE("Outputs: standard output once a run, and no file twice")
    {
        const test::TempDir dir("files_twice");
        Outputs outputs;
        outputs.stage("-", "one");
        CHECK(outputs.has_standard_output());
        CHECK(usage_error([&] { outputs.stage("-", "two"); }) ==
              "'-': standard output takes one output of a run");
        outputs.stage(dir / "a.txt", "a");
        CHECK(usage_error([&] { outputs.stage(dir.path() / "." / "a.txt", "again"); }) ==
              "cannot write '" + (dir.path() / "." / "a.txt").string() +
                  "': two outputs of the run have that name");
    }
}
