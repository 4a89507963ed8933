// The LUT study's second part: the full model (on-full) three ways, measured side by side in one
// run: arithmetic, onlab's one 2D RGBA table (on-full+lut) and the chapter's 3D proposal, at
// several sizes and formats (memory, error away from and at grazing, frame time).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gl/shader_source.h"
#include "platform/headless.h"
#include "studies/timing.h"

namespace onlab {

// One form measured: its error through the GLSL against the double on-full and its frames.
struct FullFormResult {
    std::string form;   // "arithmetic on-full", "2D RGBA table (on-full+lut)", "3D table ..."
    int dimensions = 0; // of its table: 0 (none), 2 or 3
    int size = 0;       // texels along an axis
    std::string format; // the texel format's name, "-" for the arithmetic form
    size_t bytes = 0;
    double err_away_max = 0, err_away_rms = 0, err_grazing_max = 0, err_grazing_rms = 0;
    std::vector<double> ms; // every frame, in run order
    SignTest vs_arithmetic; // against the arithmetic form's frames (the first form's)
};

struct FullLutReport {
    std::string renderer;
    std::vector<double> lambert_ms;    // timed beside the forms: "shading" is the median above it
    std::vector<FullFormResult> forms; // the arithmetic form first
};

// The full model's forms measured side by side. Progress on stderr.
FullLutReport run_full_lut_study(const platform::HeadlessContext& context,
                                 const ShaderLibrary& library, int frames);

// A Markdown section headed "## The full model through a table", and the JSON of it.
std::string full_lut_markdown(const FullLutReport& report);
nlohmann::ordered_json full_lut_json(const FullLutReport& report);

} // namespace onlab
