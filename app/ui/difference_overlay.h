// What the window draws over the grid: the row and column labels, and each difference row's colour
// bar with the row's figures (max and RMS of |model - reference|).
#pragma once

#include <map>
#include <vector>

#include "scene/layout.h"
#include "scene/scene.h"

namespace onlab::ui {

struct DifferenceStats {
    double max = 0, rms = 0;
};

// |row model - reference| in pi Lr/(rho E0) over the visible disc of every sphere of the row,
// on the double reference: the figures under the heat map.
DifferenceStats difference_stats(const GridScene& scene, int row);

// The difference rows' figures, recomputed only when what they depend on changes (not every
// frame: each is thousands of double-precision evaluations).
class DifferenceCache {
  public:
    const DifferenceStats& get(const GridScene& scene, int row);

  private:
    std::vector<double> key_; // everything the figures depend on, as numbers
    std::map<int, DifferenceStats> stats_;
};

// Labels, and the difference rows' colour bars with their figures, over the grid laid out in
// `frame` (ImGui's background draw list: under the panels).
void overlay(const GridScene& scene, const Frame& frame, DifferenceCache& cache);

} // namespace onlab::ui
