// What the window draws over the grid: the labels fitted by scene/label_layout.h (the row and
// column labels, the free spheres' labels, each difference row's colour bar with its figures),
// in Dear ImGui's own font.
#pragma once

#include <map>
#include <vector>

#include "scene/difference_stats.h"
#include "scene/label_layout.h"
#include "scene/layout.h"
#include "scene/scene.h"

namespace onlab::ui {

// The difference rows' figures, recomputed only when what they depend on changes (not every
// frame: each is thousands of double-precision evaluations).
class DifferenceCache {
  public:
    const DifferenceStats& get(const GridScene& scene, int row);

  private:
    std::vector<double> key_; // everything the figures depend on, as numbers
    std::map<int, DifferenceStats> stats_;
};

// ImGui's default font (ProggyClean, 13 px, ASCII only), as the labels measure it: one size, so
// labels abbreviate or drop rather than shrink. Call inside an ImGui frame.
LabelFont window_label_font();

// The labels over the grid laid out in `frame` (ImGui's background draw list: under the panels).
void overlay(const GridScene& scene, const Frame& frame, DifferenceCache& cache);

} // namespace onlab::ui
