// The energy subcommands: `onlab albedo` (each model's directional albedo, the white furnace)
// and `onlab truth` (the V-cavity simulation of app/truth/vcavity.h on eval's CSV).
#pragma once

#include <string>
#include <vector>

#include "base/isolate.h"
#include "brdf/models.h"
#include "brdf/roughness_units.h"
#include "truth/vcavity.h"
#include "user/user_shader.h"

namespace onlab {

inline const char* const kDefaultAlbedoSigmas = "0,0.2,0.4,0.6,0.8,1";

struct AlbedoArgs {
    std::string models, sigmas, rho = "1", angles, markdown; // sigmas: kDefaultAlbedoSigmas
    std::string roughness; // r in [0, 1] instead of --sigmas (docs/roughness.md)
    std::string backend = "cpu", glsl_dir, platform; // gl: the GLSL through GlEvaluator
    std::vector<std::string> params;                 // --param of user models
    UserLimits limits;
    // --timeout: a user model's child's wall clock (gl only)
    double timeout = kDefaultTimeoutSeconds;
};

struct TruthArgs {
    // truth::Options' own defaults, as the options write them.
    std::string samples = std::to_string(truth::Options{}.samples),
                seed = std::to_string(truth::Options{}.seed), threads, density = "solid-angle";
    bool two_bounce = false;
};

// What albedo integrates, checked before any work (and --markdown's path).
struct AlbedoJob {
    std::vector<Model> models;
    std::vector<double> sigmas;
    bool in_r = false; // given as --roughness: the CSV and the table have an r column too
    double rho;
    std::vector<double> angles; // theta_i, radians
    bool gl = false;            // --backend gl: the models' GLSL, one batch per quadrature
    UserParams params;
    UserLimits limits;
    std::vector<UserShader> users; // the user models, loaded and checked before any work
};
AlbedoJob albedo_job(const AlbedoArgs& a);

// Truth's options checked into the simulation's (no progress callback).
truth::Options truth_options(const TruthArgs& a);

int run_albedo(const AlbedoArgs& a);
int run_truth(const TruthArgs& a);

// The models `albedo` integrates by default: every model but the +lut ones, whose double
// reference is the function their table approximates (the same albedo).
std::string default_albedo_models();

} // namespace onlab
