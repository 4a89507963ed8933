// Which sphere program draws a run of spheres: the key of the renderer's compiled programs.
#pragma once

#include <optional>
#include <tuple>

#include "brdf/models.h"

namespace onlab {

struct ProgramKey {
    // A per-model program's model (ONLAB_MODEL); none in the uniform switch's one program, which
    // takes the model as a uniform, and in a user model's.
    std::optional<ModelId> model;
    bool lut = false; // a per-model program's LUT switch, compiled in (ONLAB_USE_LUT)
    std::optional<ModelId> reference; // the difference view's: |model - reference|
    int user = -1;      // a user model's program: its index in the renderer's user shaders
    bool tiles = false; // the program that draws the grid as tiles (ONLAB_TILES)

    bool is_user() const { return user >= 0; }
    bool operator<(const ProgramKey& o) const
    {
        return std::tie(model, lut, reference, user, tiles) <
               std::tie(o.model, o.lut, o.reference, o.user, o.tiles);
    }
    bool operator==(const ProgramKey& o) const
    {
        return std::tie(model, lut, reference, user, tiles) ==
               std::tie(o.model, o.lut, o.reference, o.user, o.tiles);
    }
};

} // namespace onlab
