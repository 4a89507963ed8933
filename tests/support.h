// Test helpers: run the onlab executable, temporary directories, the source tree's paths.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace onlab::test {

// As base/isolate.h's kIsolateBoundsMemory, for the test executables that link no onlab library:
// a sanitizer's shadow memory is over any RLIMIT_AS, so onlab built with one skips the limit.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kIsolateBoundsMemory = false;
#else
constexpr bool kIsolateBoundsMemory = true;
#endif

struct RunResult {
    int exit_code;
    std::string out, err;
};

// Runs build/onlab with the arguments (each shell-quoted) and `input` on stdin.
RunResult run_onlab(const std::vector<std::string>& args, const std::string& input = "",
                    const std::vector<std::string>& env = {});

// Runs `exe` (build/onlab unless given) with `args` in the working directory `dir`, nothing on
// stdin. `prefix` goes before the executable (unprivileged_prefix(), to drop root).
RunResult run_onlab_in(const std::filesystem::path& dir, const std::vector<std::string>& args,
                       const std::string& exe = ONLAB_EXE, const std::string& prefix = "");

// What runs onlab as a user who is not root: "" when the tests are not root, setpriv's command
// (as nobody) when they are, nullopt when they are root and setpriv is missing (a permission
// test then cannot run: every file is readable and writable to root).
std::optional<std::string> unprivileged_prefix();

// A fresh empty directory under the build tree, removed with its contents at scope exit.
class TempDir {
  public:
    explicit TempDir(const std::string& name);
    ~TempDir();
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& leaf) const { return path_ / leaf; }

  private:
    std::filesystem::path path_;
};

// OpenImageIO's ImageBufAlgo::compare at its testsuite's thresholds: fail 0.004, at most 0.02%
// of the pixels failing, hard fail 0.012. On failure writes a x10 |difference| image to
// `diff_path` and says where the worst pixel is.
struct Comparison {
    bool ok;
    std::string message;
};
Comparison compare_images(const std::filesystem::path& actual, const std::filesystem::path& golden,
                          const std::filesystem::path& diff_path, int subimage = 0);
// How many subimages (a GIF's frames) the file holds; 0 if it cannot be read.
int subimages_of(const std::filesystem::path& path);

// Polls done() every 50 ms until it holds or `seconds` pass; whether it held.
bool wait_for(const std::function<bool()>& done, int seconds);

std::filesystem::path source_dir(); // the repository root
std::filesystem::path glsl_dir();   // <root>/glsl
std::string read_file(const std::filesystem::path& path);
// Writes text as its bytes (a NUL included), making the folders on the way.
void write_file(const std::filesystem::path& path, const std::string& text);
std::vector<std::string> lines_of(const std::string& text);

// One row of tests/data/oren_nayar_values.csv, the values of Lr/E0 (1/sr) computed independently
// of onlab from the paper's equations: the inputs as the file writes them and as numbers, and
// the value of each model column (lambert, on-full, on-full-l1, on-simple, on-simple-057).
struct ReferenceRow {
    std::string inputs; // "theta_i,theta_r,phi,sigma,rho", the row's first five fields as written
    double theta_i, theta_r, phi, sigma, rho;
    std::map<std::string, double> value;
};
// The file's rows in its order; std::runtime_error naming the line if one is malformed, so that a
// broken file fails the tests that read it rather than leaving them less to check.
std::vector<ReferenceRow> reference_values();

// Ends a test's forked child at once (_exit: the parent's atexit handlers and static destructors
// are not the child's to run), with its gcov counters written first in the coverage build, so
// that what the child ran counts.
[[noreturn]] void exit_child(int status);

// What f() returns, run in a forked child (with the default fatal-signal handlers, not
// doctest's), so that process-wide state it spoils or a crash dies with the child: the text, or
// "crashed (signal N)", or "no answer in N s" (the child then killed).
std::string said_in_child(const std::function<std::string()>& f, int seconds = 20);

} // namespace onlab::test
