// The labels fitted to the image: every text at a size and in a form that keeps it legible,
// inside the image and clear of the other labels and of the spheres. What does not fit shrinks,
// then abbreviates, then drops. `onlab render --labels` (OpenImageIO) and the window (Dear ImGui)
// both draw this layout, each measuring text with its own font.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scene/difference_stats.h"
#include "scene/layout.h"
#include "scene/scene.h"

namespace onlab {

// A rectangle in pixels from the image's top-left corner.
struct Box {
    double x0, y0, x1, y1;
};
// Whether two boxes overlap or come closer than `gap`.
bool boxes_meet(const Box& a, const Box& b, double gap = 0);

// What the drawing side's font makes of a text: width and height in pixels at `size` px.
struct TextExtent {
    double width, height;
};
using MeasureText = std::function<TextExtent(const std::string& text, int size)>;

struct LabelFont {
    MeasureText measure;
    int size;     // what the labels are drawn at where there is room
    int min_size; // the smallest legible size: below it a label abbreviates or drops instead
};

enum class LabelKind { column, header, row, legend, sphere, caption };

// A text drawn at (x, y): its centre if `centred`, else its left edge; y is its vertical centre.
struct FittedLabel {
    std::string text;
    double x, y;
    bool centred;
    int size;
    LabelKind kind;
    Box box;               // its extent there, as the font measured it
    bool backdrop = false; // a free sphere's label over a grid sphere: drawn on a dark box
};

// A difference row's colour bar: heat(t) left to right for t in [0, 1], that is 0 to the scene's
// difference_scale. `beyond`, a marker past the bar's top, is drawn when the row's max exceeds
// the scale (the heat map is saturated there).
struct ColourBar {
    int row;
    Box bar;
    bool saturated;
    Box beyond;
};

struct FittedLabels {
    std::vector<FittedLabel> labels;
    std::vector<ColourBar> bars;
    std::vector<Box> grid_spheres, free_spheres; // what the labels keep clear of
    double left = 0;          // the free part of the image starts here (the window's panels)
    int dropped = 0;          // labels left out for want of room
    bool abbreviated = false; // the columns show sigma without its unit: the header has it
};

// The difference rows' figures, as the caller computes or caches them.
using StatsOfRow = std::function<DifferenceStats(int row)>;

// The sigma of each column above it ("sigma = 0.20 rad", or "0.20" under a header "sigma (rad)"
// where that does not fit, then every k-th column where even that does not), the model
// beside each row (a difference row's "|a - b|", then "a - b"; shrunk, then cut short with ".."),
// under each difference row its colour bar with the scale, the row's max and RMS and whether it
// saturates, and beside each free sphere its model and sigma. ASCII only: OpenImageIO 2.4 draws
// other characters as empty boxes. Whatever `scene.labels` says: the caller decides whether to draw
// labels.
FittedLabels fit_labels(const GridScene& scene, const Frame& frame, const LabelFont& font,
                        const StatsOfRow& stats);
// The same around the grid's placements already laid out (none where the scene draws no grid):
// scene/frame_plan.h's, which the frame's draws come from too.
FittedLabels fit_labels(const GridScene& scene, const Frame& frame, const LabelFont& font,
                        const StatsOfRow& stats, const std::vector<SpherePlacement>& grid);

// What makes a layout illegible: a label or bar outside the free part of the image, two of them
// meeting, a grid label on a sphere, or a free sphere's label on a free sphere or on a grid sphere
// without its backdrop. One line per problem; empty if there is none.
std::vector<std::string> label_problems(const FittedLabels& fitted, const Frame& frame);

// The window's panels: a column on the left, 380 px wide and 10 px from the edge, or only their
// title bars, 110 px wide, when collapsed; a small window starts with them collapsed. The grid
// keeps clear of the column (Frame::left_inset_px).
constexpr double kPanelWidthPx = 380, kCollapsedPanelWidthPx = 110;
bool window_starts_collapsed(int width, int height);
double window_left_inset(bool collapsed);

} // namespace onlab
