// Errors carried to main(), which prints one line and returns the exit code.
#pragma once

#include <stdexcept>
#include <string>

namespace onlab {

// Bad input from the user (arguments, files, stdin, shaders in --glsl-dir): exit code 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The machine cannot do what was asked (no GL 3.3 context, ...): also exit code 2, as the
// user can only change what they ask for or where they run it.
struct EnvironmentError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// An error that is already on stderr: a Watchdog that fired in run_isolated's child printed its
// line there and exited with code 2 (base/watchdog.h). main prints nothing more, exit code 2.
struct ReportedError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Runs f(), naming `option` in any UsageError it raises: the layers below say what is wrong with a
// value ("'x.jpg': the extension must be .png or .exr"), the command line says which option it
// came from ("--screenshot 'x.jpg': ..."), so the same check serves --out and --screenshot.
template <typename F> decltype(auto) for_option(const std::string& option, F&& f)
{
    try {
        return f();
    } catch (const UsageError& e) {
        throw UsageError(option + " " + e.what());
    }
}

} // namespace onlab
