// Test helpers.
#include "support.h"

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <thread>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

#ifdef ONLAB_COVERAGE_BUILD
extern "C" void __gcov_dump();
#endif

namespace onlab::test {

namespace {

std::string quote(const std::string& s)
{
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Runs `cmd`, whose stdout and stderr go to `streams`/stdout and /stderr.
RunResult finish(const std::string& cmd, const fs::path& streams)
{
    const int status = std::system(cmd.c_str());
    RunResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = read_file(streams / "stdout");
    r.err = read_file(streams / "stderr");
    return r;
}

} // namespace

RunResult run_onlab(const std::vector<std::string>& args, const std::string& input,
                    const std::vector<std::string>& env)
{
    static int counter = 0;
    const TempDir dir("run" + std::to_string(getpid()) + "_" + std::to_string(counter++));
    {
        std::ofstream(dir / "stdin") << input;
    }
    std::string cmd = "cd " + quote(dir.path().string()) + " && env";
    for (const std::string& e : env)
        cmd += " " + quote(e);
    cmd += " " + quote(ONLAB_EXE);
    for (const std::string& a : args)
        cmd += " " + quote(a);
    cmd += " <stdin >stdout 2>stderr";
    return finish(cmd, dir.path());
}

RunResult run_onlab_in(const fs::path& dir, const std::vector<std::string>& args,
                       const std::string& exe, const std::string& prefix)
{
    static int counter = 0;
    const TempDir streams("streams" + std::to_string(getpid()) + "_" + std::to_string(counter++));
    std::string cmd = "cd " + quote(dir.string()) + " && " + prefix + quote(exe);
    for (const std::string& a : args)
        cmd += " " + quote(a);
    cmd += " </dev/null >" + quote((streams / "stdout").string()) + " 2>" +
           quote((streams / "stderr").string());
    return finish(cmd, streams.path());
}

std::optional<std::string> unprivileged_prefix()
{
    if (geteuid() != 0)
        return "";
    if (std::system("command -v setpriv >/dev/null") != 0)
        return std::nullopt;
    return "setpriv --reuid=65534 --regid=65534 --clear-groups ";
}

// The process id keeps suites that CTest runs side by side (the _egl ones) out of each other's way.
TempDir::TempDir(const std::string& name)
    : path_(fs::path(ONLAB_TEST_TMP) / (name + "." + std::to_string(getpid())))
{
    fs::remove_all(path_);
    fs::create_directories(path_);
}

TempDir::~TempDir()
{
    std::error_code ec;
    fs::remove_all(path_, ec);
}

Comparison compare_images(const fs::path& actual, const fs::path& golden, const fs::path& diff_path,
                          int subimage)
{
    namespace OIIO = OIIO_NAMESPACE;
    const OIIO::ImageBuf a(actual.string(), subimage, 0), g(golden.string(), subimage, 0);
    const auto cmp = OIIO::ImageBufAlgo::compare(a, g, 0.004f, 0.004f);
    const size_t pixels = size_t(a.spec().width) * a.spec().height;
    const bool same_size = a.spec().width == g.spec().width && a.spec().height == g.spec().height;
    const bool ok =
        same_size && !cmp.error && cmp.maxerror <= 0.012 && cmp.nfail <= pixels * 0.0002;
    std::ostringstream m;
    m << "max error " << cmp.maxerror << " at pixel (" << cmp.maxx << ", " << cmp.maxy << "), "
      << cmp.nfail << " of " << pixels << " pixels over 0.004";
    if (!same_size)
        m << "; sizes differ: " << a.spec().width << "x" << a.spec().height << " against "
          << g.spec().width << "x" << g.spec().height;
    if (!ok && same_size) {
        OIIO::ImageBuf d = OIIO::ImageBufAlgo::absdiff(a, g);
        d = OIIO::ImageBufAlgo::mul(d, 10.0f);
        d.write(diff_path.string());
        m << "; actual " << actual << ", |diff| x10 " << diff_path;
    }
    return {ok, m.str()};
}

int subimages_of(const fs::path& path)
{
    namespace OIIO = OIIO_NAMESPACE;
    auto in = OIIO::ImageInput::open(path.string());
    if (!in)
        return 0;
    int n = 0;
    while (in->seek_subimage(n, 0))
        ++n;
    return n;
}

bool wait_for(const std::function<bool()>& done, int seconds)
{
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    while (std::chrono::steady_clock::now() < until) {
        if (done())
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

fs::path source_dir() { return ONLAB_SOURCE_DIR; }
fs::path glsl_dir() { return source_dir() / "glsl"; }

std::string read_file(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

namespace {

std::vector<std::string> split_commas(const std::string& line)
{
    std::vector<std::string> fields;
    std::istringstream in(line);
    for (std::string field; std::getline(in, field, ',');)
        fields.push_back(field);
    return fields;
}

} // namespace

std::vector<ReferenceRow> reference_values()
{
    const fs::path path = source_dir() / "tests/data/oren_nayar_values.csv";
    const std::string inputs = "theta_i,theta_r,phi,sigma,rho";
    std::vector<std::string> header;
    std::vector<ReferenceRow> rows;
    int n = 0;
    for (const std::string& line : lines_of(read_file(path))) {
        const std::string where = path.string() + ":" + std::to_string(++n);
        if (line.empty() || line[0] == '#')
            continue;
        if (header.empty()) {
            header = split_commas(line);
            if (line.rfind(inputs + ",", 0) != 0 || header.size() < 6)
                throw std::runtime_error(where + ": expected the header " + inputs + ",MODEL...");
            continue;
        }
        const std::vector<std::string> fields = split_commas(line);
        if (fields.size() != header.size())
            throw std::runtime_error(where + ": " + std::to_string(fields.size()) +
                                     " fields, not " + std::to_string(header.size()));
        std::vector<double> v;
        for (const std::string& f : fields) {
            char* end = nullptr;
            v.push_back(std::strtod(f.c_str(), &end));
            if (f.empty() || *end != '\0')
                throw std::runtime_error(where + ": '" + f + "' is not a number");
        }
        const std::string given =
            fields[0] + "," + fields[1] + "," + fields[2] + "," + fields[3] + "," + fields[4];
        ReferenceRow r{given, v[0], v[1], v[2], v[3], v[4], {}};
        for (size_t c = 5; c < header.size(); ++c)
            r.value[header[c]] = v[c];
        rows.push_back(r);
    }
    if (rows.empty())
        throw std::runtime_error(path.string() + ": no rows");
    return rows;
}

void exit_child(int status)
{
#ifdef ONLAB_COVERAGE_BUILD
    // As app/base/coverage.h's dump_coverage (this library links no onlab layer): a file-size cap
    // the test put on the child lifted first, or the .gcda files it writes are cut short.
    rlimit cap{};
    if (::getrlimit(RLIMIT_FSIZE, &cap) == 0 && cap.rlim_cur != cap.rlim_max) {
        cap.rlim_cur = cap.rlim_max;
        ::setrlimit(RLIMIT_FSIZE, &cap);
    }
    __gcov_dump();
#endif
    ::_exit(status);
}

std::string said_in_child(const std::function<std::string()>& f, int seconds)
{
    int fds[2];
    if (::pipe(fds) != 0)
        throw std::runtime_error("said_in_child: no pipe");
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0)
        throw std::runtime_error("said_in_child: no fork");
    if (pid == 0) {
        ::close(fds[0]);
        for (const int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGILL, SIGFPE})
            std::signal(sig, SIG_DFL); // doctest's handlers belong to the parent's test run
        const std::string said = f();
        (void)!::write(fds[1], said.data(), said.size());
        exit_child(0);
    }
    ::close(fds[1]);
    std::string said;
    const bool ended = wait_for(
        [&] {
            pollfd p{fds[0], POLLIN, 0};
            if (::poll(&p, 1, 0) <= 0)
                return false; // nothing yet: wait_for polls again in 50 ms
            char buf[4096];
            const ssize_t n = ::read(fds[0], buf, sizeof buf);
            if (n > 0)
                said.append(buf, size_t(n));
            return n <= 0;
        },
        seconds);
    ::close(fds[0]);
    if (!ended)
        ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!ended)
        return "no answer in " + std::to_string(seconds) + " s";
    if (WIFSIGNALED(status))
        return "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
    return said;
}

void write_file(const fs::path& path, const std::string& text)
{
    if (path.has_parent_path())
        fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> lines_of(const std::string& text)
{
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

} // namespace onlab::test
