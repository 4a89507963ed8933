// Inside the label fitting (scene/label_layout.cpp and label_legends.cpp): what is placed so far
// and the test a candidate must pass to join it.
#pragma once

#include <string>
#include <vector>

#include "scene/label_layout.h"

namespace onlab::detail {

constexpr double kGap = 2; // px kept between two labels, and between a label and a sphere

std::string format_number(const char* format, double value);

// Why box `b` of a label of `kind` cannot stay where it is against what `placed` holds (its
// spheres and the image's free part; not its labels), or empty.
std::string problem_with(const Box& b, LabelKind kind, bool backdrop, const FittedLabels& placed,
                         const Frame& frame, double gap);

struct Fitter {
    const Frame& frame;
    const LabelFont& font;
    FittedLabels& out;

    FittedLabel text(const std::string& s, double x, double y, bool centred, int size,
                     LabelKind kind) const;
    // Every candidate free of problems, kGap from each other and from everything placed.
    bool fits(const std::vector<FittedLabel>& labels, const std::vector<ColourBar>& bars) const;
    void place(const std::vector<FittedLabel>& labels, const std::vector<ColourBar>& bars);
};

// The caption in the band under the grid: the scene's caption (a sweep's frame), then the light's
// direction, shorter where the full form does not fit.
void fit_caption(Fitter& f, const GridScene& scene);

// The light's direction in words, most explicit first ("light 45 deg from the view axis, from the
// upper left (azimuth 135 deg)"), for the caption.
std::vector<std::string> light_descriptions(double theta_deg, double phi_deg);

// Each difference row's colour bar and figures under its label; every row in the same form.
void fit_legends(Fitter& f, const GridScene& scene, const std::vector<SpherePlacement>& grid,
                 const StatsOfRow& stats);

// Each free sphere's model and sigma beside it: below, above, right or left, clear of every
// sphere where it can be, else over the grid's spheres on a backdrop.
void fit_free_spheres(Fitter& f, const GridScene& scene);

} // namespace onlab::detail
