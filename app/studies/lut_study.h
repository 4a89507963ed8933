// onlab's LUT study: table size, texel format, domain, texel centring and filtering, each with
// its error, memory and time, against the exact trig-free on-simple (onlab bench --lut-study).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gl/shader_source.h"
#include "platform/headless.h"
#include "studies/lut_study_full.h"
#include "studies/timing.h"

namespace onlab {

// The study's shader variant `name` (cos_centred, cos_signed, volume): a directory of files that
// replace glsl/'s at the same paths (a ShaderLibrary overlay), from app/studies/lut_study/ in the
// source tree or share/onlab/lut-study/ where installed.
std::filesystem::path lut_study_shaders(const std::string& name);

// One table measured: its layout, its error over the dense grid against the double on-simple
// (away from grazing and at it) and its frames.
struct LutTableResult {
    std::string mapping, format, filter;
    int size = 0;
    size_t bytes = 0;
    double err_away_max = 0, err_away_rms = 0, err_grazing_max = 0;
    std::vector<double> ms; // every frame, in run order
    SignTest vs_exact;      // against the exact on-simple's frames
    // A nearest-filtered table against the same table filtered linearly; empty for the linear.
    std::optional<SignTest> vs_linear;
};

struct LutStudyReport {
    std::string renderer;
    int frames = 0;
    // Beside the tables, in the same run: lambert's and the exact on-simple's frames, and the
    // exact form's own error (float rounding only).
    std::vector<double> lambert_ms, exact_ms;
    double exact_away_max = 0, exact_grazing_max = 0;
    std::vector<LutTableResult> tables;
    FullLutReport full; // the full model's forms (studies/lut_study_full.h)
};

// Progress on stderr.
LutStudyReport run_lut_study(const platform::HeadlessContext& context, const ShaderLibrary& library,
                             int frames);

std::string lut_study_markdown(const LutStudyReport& report);
std::string lut_study_json(const LutStudyReport& report);

} // namespace onlab
