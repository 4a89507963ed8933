// `onlab bench` (speed and error of every model, or one of its studies), `onlab stability` (the
// extreme regions) and `onlab lut` (a sin*tan table as EXR).
#pragma once

#include <string>

#include "studies/bench.h"
#include "user/user_shader.h"

namespace onlab {

struct BenchArgs {
    std::string size = "1280x720", grid = "4x6", frames = "30", models, json, markdown,
                dispatch = "both", glsl_dir, samples = "4", geometry = "impostor",
                format = "rgba16f";
    bool scaling = false, lut_study = false, timing_only = false;
    std::string error_table;
    std::vector<std::string> params; // --param of user models
    UserLimits limits;               // their bounds (--compile-timeout, --eval-timeout, ...)
    double timeout = 600;            // --timeout: a user model's child's wall clock
};

struct StabilityArgs {
    std::string models, json, markdown, glsl_dir;
    std::vector<std::string> params; // --param of user models
    UserLimits limits;
    double timeout = 600; // --timeout: a user model's child's wall clock
};

struct LutArgs {
    std::string out = "lut.exr", size = "512";
    bool chapter = false;
    std::string preview; // also a viewable PNG of the table (render/lut_preview.h)
};

// Bench's frame, frames, samples, models and dispatch, checked.
BenchOptions bench_options(const BenchArgs& a);

// What lut writes, checked before the table is made: its size a side, an .exr --out and a .png
// --preview (empty: none).
struct LutJob {
    int size;
    std::string out;
    bool chapter;
    std::string preview;
};
LutJob lut_job(const LutArgs& a);

int run_bench_command(const BenchArgs& a, const std::string& platform_name);
int run_stability(const StabilityArgs& a, const std::string& platform_name);
int run_lut(const LutArgs& a);

} // namespace onlab
