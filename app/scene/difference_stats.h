// The difference view's figures: max and RMS of |model - reference| over a difference row, which
// the window shows under its colour bar and `onlab render` draws and writes as metadata.
#pragma once

#include "scene/scene.h"

namespace onlab {

struct DifferenceStats {
    double max = 0, rms = 0;
};

// |row model - reference| in pi Lr/(rho E0) over the visible disc of every sphere of the row, on
// the double reference, with each cell's model as drawn (the error budget's choice where it made
// one): the figures under the heat map. Light and albedo (green) as the shader has them.
DifferenceStats difference_stats(const GridScene& scene, int row);

} // namespace onlab
