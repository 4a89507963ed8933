// `onlab bench` (speed and error of every model, or one of its studies), `onlab stability` (the
// extreme regions) and `onlab lut` (a sin*tan table as EXR).
#pragma once

#include <string>

#include "base/format.h"
#include "base/isolate.h"
#include "base/parse.h"
#include "studies/bench.h"
#include "user/user_shader.h"

namespace onlab {

// --geometry's and --format's words for BenchOptions' values.
const char* geometry_word(Geometry geometry);
const char* format_word(GLenum color_format);

// Each default is BenchOptions' own, as its option writes it, but --dispatch's: the command times
// both designs unless told (BenchOptions' default, the main design alone, is the other studies').
struct BenchArgs {
    std::string size = format_text("%dx%d", BenchOptions{}.width, BenchOptions{}.height),
                grid = format_text("%dx%d", BenchOptions{}.rows, BenchOptions{}.columns),
                frames = std::to_string(BenchOptions{}.frames), models, json, markdown,
                dispatch = "both", glsl_dir, samples = std::to_string(BenchOptions{}.samples),
                geometry = geometry_word(BenchOptions{}.geometry),
                format = format_word(BenchOptions{}.color_format);
    bool scaling = false, lut_study = false, timing_only = false;
    std::string error_table;
    std::vector<std::string> params; // --param of user models
    UserLimits limits;               // their bounds (--compile-timeout, --eval-timeout, ...)
    double timeout = kDefaultTimeoutSeconds; // --timeout: a user model's child's wall clock
};

struct StabilityArgs {
    std::string models, json, markdown, glsl_dir;
    std::vector<std::string> params; // --param of user models
    UserLimits limits;
    double timeout = kDefaultTimeoutSeconds; // --timeout: a user model's child's wall clock
};

struct LutArgs {
    std::string out = "lut.exr", size = std::to_string(kDefaultLutSize);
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
