// The difference view's heat map, mirrored from glsl/heat.glsl for the colour bars that `render`
// and the window draw beside it.
#pragma once

#include <algorithm>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace onlab {

inline glm::vec3 heat(float t)
{
    t = std::clamp(t, 0.0f, 1.0f);
    const glm::vec3 c[] = {{0.0f, 0.0f, 0.0f},
                           {0.12f, 0.0f, 0.25f},
                           {0.75f, 0.02f, 0.05f},
                           {1.0f, 0.6f, 0.0f},
                           {1.0f, 1.0f, 1.0f}};
    const int i = std::min(3, static_cast<int>(t / 0.25f));
    return glm::mix(c[i], c[i + 1], (t - 0.25f * i) / 0.25f);
}

} // namespace onlab
