// The energy subcommands: `onlab albedo` (each model's directional albedo, the white furnace)
// and `onlab truth` (the V-cavity simulation of app/truth/vcavity.h on eval's CSV).
#pragma once

#include <string>

namespace onlab {

struct AlbedoArgs {
    std::string models, sigmas = "0,0.2,0.4,0.6,0.8,1", rho = "1", angles, markdown;
};

struct TruthArgs {
    std::string samples = "1000000", seed = "1", threads, density = "solid-angle";
    bool two_bounce = false;
};

int run_albedo(const AlbedoArgs& a);
int run_truth(const TruthArgs& a);

// The models `albedo` integrates by default: every model but the +lut ones, whose double
// reference is the function their table approximates (the same albedo).
std::string default_albedo_models();

} // namespace onlab
