// cli/user_child.h: which commands fork, their child's bounds, and the fields of its result.
#include "cli/user_child.h"

#include <cstdint>
#include <cstring>

#include "base/errors.h"
#include "base/parse.h"

namespace onlab {

UserChild user_child(const std::vector<Model>& models, const UserLimits& limits, double seconds,
                     const std::string& verb)
{
    UserChild child;
    std::string names;
    for (const Model& m : models)
        if (m.is_user() && names.find(m.name()) == std::string::npos) {
            child.isolated = true;
            names += (names.empty() ? "" : ", ") + m.name();
        }
    child.limits.memory_bytes = limits.memory_bytes;
    child.limits.seconds = seconds;
    child.limits.what = verb + " " + printable(cut_text(names, 200));
    return child;
}

void put_field(std::string& out, const void* data, std::size_t bytes)
{
    const std::uint64_t n = bytes;
    out.append(reinterpret_cast<const char*>(&n), sizeof n);
    if (bytes > 0) // data may be null for an empty vector's
        out.append(static_cast<const char*>(data), bytes);
}

std::optional<std::string> take_field(const std::string& in, std::size_t& at)
{
    if (at == in.size())
        return std::nullopt;
    std::uint64_t n = 0;
    if (in.size() - at < sizeof n)
        throw EnvironmentError("the child's results came back cut short");
    std::memcpy(&n, in.data() + at, sizeof n);
    at += sizeof n;
    if (in.size() - at < n)
        throw EnvironmentError("the child's results came back cut short");
    at += n;
    return in.substr(at - n, n);
}

std::string pack(const std::vector<std::string>& fields)
{
    std::string out;
    for (const std::string& f : fields)
        put_field(out, f);
    return out;
}

std::vector<std::string> unpack(const std::string& bytes, std::size_t count)
{
    std::vector<std::string> fields;
    std::size_t at = 0;
    while (std::optional<std::string> field = take_field(bytes, at))
        fields.push_back(std::move(*field));
    if (fields.size() != count)
        throw EnvironmentError("the child's results came back malformed (" +
                               std::to_string(fields.size()) + " fields, not " +
                               std::to_string(count) + ")");
    return fields;
}

} // namespace onlab
