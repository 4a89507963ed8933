// libFuzzer target for the scene parser: a documented UsageError is the answer to bad input; a
// crash, a sanitizer report, any other exception or a scene outside the format's ranges is a bug.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "base/errors.h"
#include "oracle.h"
#include "scene/scene_file.h"

namespace {

[[noreturn]] void bug(const std::string& what) { onlab::test::bug("fuzz_scene", what); }

void check_range(double v, double lo, double hi, const char* what)
{
    if (!std::isfinite(v) || v < lo || v > hi)
        bug(std::string("accepted ") + what + " = " + std::to_string(v));
}

void check_albedo(const glm::dvec3& rho, const char* what)
{
    for (int c = 0; c < 3; ++c)
        check_range(rho[c], 0, 1, what);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    onlab::GridScene s;
    try {
        s = onlab::parse_scene(in, "fuzz.json");
    } catch (const onlab::UsageError& e) {
        // Documented: bad JSON, an unknown key, a wrong type, a value out of range; one line.
        onlab::test::check_message("fuzz_scene", e.what());
        return 0;
    }
    // The ranges scenes/README.md documents, and what the renderer relies on.
    check_range(s.light_theta_deg, 0, 180, "light.theta_deg");
    check_range(s.light_phi_deg, -360, 360, "light.phi_deg");
    check_range(s.camera_yaw_deg, -360, 360, "camera.yaw_deg");
    check_range(s.camera_pitch_deg, -89, 89, "camera.pitch_deg");
    check_range(s.lut_size, 2, 8192, "lut_size");
    if (!s.grid && s.spheres.empty())
        bug("accepted a scene with nothing in it");
    if (s.grid && (s.rows.empty() || s.sigmas.empty()))
        bug("accepted a grid without rows or sigmas");
    if (!s.grid && (!s.rows.empty() || !s.sigmas.empty()))
        bug("rows or sigmas without a grid");
    for (const double sigma : s.sigmas)
        check_range(sigma, 0, 1e6, "a grid sigma");
    check_albedo(s.rho, "the grid's rho");
    for (const onlab::FreeSphere& f : s.spheres) {
        check_range(f.center.x, 0, 1, "a sphere's center x");
        check_range(f.center.y, 0, 1, "a sphere's center y");
        check_range(f.radius, 1e-4, 1, "a sphere's radius");
        check_range(f.sigma, 0, 1e6, "a sphere's sigma");
        check_albedo(f.rho, "a sphere's rho");
    }
    std::vector<onlab::Model> models = s.rows;
    for (const onlab::FreeSphere& f : s.spheres)
        models.push_back(f.model);
    for (const onlab::Model& m : models)
        if (!(onlab::parse_model(m.name()) == m))
            bug("a model does not read back from its own name: " + m.name());
    return 0;
}
