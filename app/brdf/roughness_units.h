// Roughness in the units other tools use: OpenPBR's base_diffuse_roughness, MaterialX's and
// Blender's "roughness", r in [0, 1], mapped to the 1994 models' sigma (radians) by the mapping of
// docs/roughness.md (r = B/A of eq. 47, brdf::fon_r_from_sigma). `--roughness LIST` takes r
// wherever `--sigmas LIST` takes sigma.
#pragma once

#include <string>
#include <vector>

namespace onlab {

// The unit a list of roughness values was given, and is shown, in.
enum class RoughnessUnit { sigma_rad, r };

// r(sigma) of docs/roughness.md, in double.
double fon_r_of_sigma(double sigma);

// The largest r that a sigma onlab takes (at most kMaxSigma) reaches: the mapping tends to 0.9 as
// sigma grows, so r at or above it has no sigma (the 1994 models cannot be that rough).
double max_mapped_r();
// Why an r above max_mapped_r() is refused, after "r VALUE " in every refusal that says so.
const char* unmapped_r_why();

// The sigma whose r(sigma) is r, for r in [0, max_mapped_r()]: bisection on the monotonic
// mapping, to the last bit. Throws UsageError for r outside that range, saying why.
double sigma_of_fon_r(double r);

// "0,0.25,0.5" as r values, each mapped to sigma; a UsageError names `option` and the bad value.
std::vector<double> parse_roughness(const std::string& option, const std::string& text);

// The unit's name in a label or a table's header: "sigma (rad)" or "r (0..1)".
const char* roughness_unit_header(RoughnessUnit unit);
// A column's value in the unit: sigma itself, or r(sigma).
double in_unit(double sigma, RoughnessUnit unit);

} // namespace onlab
