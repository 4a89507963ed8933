// Sweeps: parsing, each frame's scene, each frame's file.
#include "cli/sweep.h"

#include <algorithm>
#include <cmath>
#include <regex>

#include "base/errors.h"
#include "base/format.h"
#include "base/parse.h"
#include "brdf/roughness_units.h"
#include "render/image_output.h"

namespace onlab {

namespace {

constexpr int kMaxFrames = 1000;

struct ParamInfo {
    const char* name;
    SweepParam param;
    double min, max;
    const char* unit;
    const char* above = nullptr; // why a value above max is refused, where the interval is not it
};

std::vector<ParamInfo> params()
{
    return {{"light-theta", SweepParam::light_theta, 0, 180, " deg"},
            {"light-phi", SweepParam::light_phi, -360, 360, " deg"},
            {"sigma", SweepParam::sigma, 0, kMaxSigma, " rad"},
            {"r", SweepParam::r, 0, max_mapped_r(), "", unmapped_r_why()}};
}

[[noreturn]] void bad_sweep(const std::string& text, const std::string& why)
{
    throw UsageError("--sweep '" + printable(text) + "': " + why);
}

} // namespace

Sweep parse_sweep(const std::string& text)
{
    const size_t eq = text.find('=');
    const std::string name = text.substr(0, eq);
    const std::vector<ParamInfo> all = params();
    std::vector<std::string> names;
    const ParamInfo* found = nullptr;
    for (const ParamInfo& p : all) {
        names.push_back(p.name);
        if (name == p.name)
            found = &p;
    }
    if (!found)
        bad_sweep(text, "'" + printable(name) +
                            "' is not a swept parameter: light-theta, light-phi, sigma or r" +
                            did_you_mean(name, names));
    const std::string range = eq == std::string::npos ? "" : text.substr(eq + 1);
    const std::smatch m = [&] {
        std::smatch match;
        static const std::regex form("([^:]+):([^:]+):([^:]+)");
        std::regex_match(range, match, form);
        return match;
    }();
    const auto number = [&](int k) { return m.empty() ? std::nullopt : parse_finite(m[k]); };
    const std::optional<double> given_from = number(1), given_to = number(2), given_n = number(3);
    if (!given_from || !given_to || !given_n)
        bad_sweep(text, "PARAM=FROM:TO:N expected, FROM and TO numbers, N a whole number");
    const double from = *given_from, to = *given_to, n = *given_n;
    for (int end : {1, 2}) {
        const double v = end == 1 ? from : to;
        const std::string value = std::string(found->name) + " " + m.str(end);
        if (v > found->max && found->above)
            bad_sweep(text, value + " " + found->above);
        if (v < found->min || v > found->max) {
            bad_sweep(text, format_text("%s is outside [%.6g, %.6g]%s", value.c_str(), found->min,
                                        found->max, found->unit));
        }
    }
    if (n < 1 || n > kMaxFrames || n != std::floor(n))
        bad_sweep(text, "N " + m.str(3) + " is not a whole number of frames from 1 to " +
                            std::to_string(kMaxFrames));
    return {found->param, from, to, int(n)};
}

double sweep_value(const Sweep& sweep, int k)
{
    if (sweep.frames == 1)
        return sweep.from;
    return sweep.from + (sweep.to - sweep.from) * k / (sweep.frames - 1);
}

GridScene sweep_frame(const GridScene& scene, const Sweep& sweep, int k)
{
    GridScene frame = scene;
    const double v = sweep_value(sweep, k);
    std::string value;
    switch (sweep.param) {
    case SweepParam::light_theta:
        frame.light_theta_deg = v;
        value = format_text("light theta = %.4g deg", v);
        break;
    case SweepParam::light_phi:
        frame.light_phi_deg = v;
        value = format_text("light azimuth = %.4g deg", v);
        break;
    case SweepParam::sigma:
        frame.sigmas = {v};
        frame.roughness_unit = RoughnessUnit::sigma_rad;
        value = format_text("sigma = %.3g rad", v);
        break;
    case SweepParam::r:
        frame.sigmas = {sigma_of_fon_r(v)};
        frame.roughness_unit = RoughnessUnit::r;
        value = format_text("r = %.3g", v);
        break;
    }
    frame.caption =
        "frame " + std::to_string(k + 1) + "/" + std::to_string(sweep.frames) + ": " + value + ";";
    return frame;
}

bool sweep_is_gif(const std::filesystem::path& out) { return lower_extension(out) == ".gif"; }

std::filesystem::path sweep_frame_path(const std::filesystem::path& out, int k)
{
    if (sweep_is_gif(out))
        return out;
    static const std::regex number("%0?[1-9]?d");
    const std::string file = out.filename().string();
    std::smatch m;
    if (!std::regex_search(file, m, number) ||
        std::regex_search(m.suffix().first, file.cend(), number))
        throw UsageError("--out '" + printable(out.string()) +
                         "' with --sweep: a .gif, or a file name with one frame number "
                         "(frames/sweep-%03d.png)");
    return out.parent_path() / format_text("%s%0*d%s", m.prefix().str().c_str(),
                                           m.length() > 2 ? m.str()[m.length() - 2] - '0' : 0, k,
                                           m.suffix().str().c_str());
}

} // namespace onlab
