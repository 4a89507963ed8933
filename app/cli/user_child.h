// A command's GL work, when a user model (file:PATH) is among its models, run as `onlab check`
// runs its shader: in a forked child (base/isolate.h) with --memory-limit, --timeout, and the
// driver's crash or exhausted memory said in one line with exit code 2. With built-in models only
// it runs here, as before: no fork, so the timings, the determinism and valgrind's runs (which
// must not fork) are those of onlab's own code.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/isolate.h"
#include "brdf/models.h"
#include "user/user_shader.h"

namespace onlab {

struct UserChild {
    bool isolated = false; // a user model is among the command's models: the work runs in a child
    IsolateLimits limits;  // its bounds and the noun of its messages
};

// Whether `models` hold a user model, and the child's bounds: limits.memory_bytes (the command's
// --memory-limit), `seconds` (its --timeout; 0: no bound on the whole run, the window's), and the
// messages' opening, "VERB file:a.glsl, file:b.glsl" (printable, cut).
UserChild user_child(const std::vector<Model>& models, const UserLimits& limits, double seconds,
                     const std::string& verb);

// work() here when no user model is in the command, else in the child: what it returns goes
// through encode (in the child) and decode (here) as bytes. The parent writes every file from
// what comes back, so that a child that dies leaves no file, whole or part.
template <class Work, class Encode, class Decode>
auto run_user_work(const UserChild& child, Work&& work, Encode&& encode, Decode&& decode)
    -> decltype(work())
{
    if (!child.isolated)
        return work();
    return decode(run_isolated([&] { return encode(work()); }, child.limits));
}

// Fields packed into one string and back: unpack throws EnvironmentError unless it finds exactly
// `count` of them.
std::string pack(const std::vector<std::string>& fields);
std::vector<std::string> unpack(const std::string& bytes, std::size_t count);

// run_user_work for work that returns `count` strings (a report's Markdown and JSON, say).
template <class Work>
std::vector<std::string> run_user_texts(const UserChild& child, std::size_t count, Work&& work)
{
    return run_user_work(
        child, work, [](const std::vector<std::string>& t) { return pack(t); },
        [count](const std::string& bytes) { return unpack(bytes, count); });
}

// The child's results as length-prefixed fields: put_field appends one to `out`; take_field reads
// the one at `at` and moves `at` past it (nullopt at the end of `in`; EnvironmentError if it is
// cut short).
void put_field(std::string& out, const void* data, std::size_t bytes);
inline void put_field(std::string& out, const std::string& field)
{
    put_field(out, field.data(), field.size());
}
std::optional<std::string> take_field(const std::string& in, std::size_t& at);

} // namespace onlab
