// The BRDF plot: the paper's classic figure of radiance against view angle, for the rows' models.
#pragma once

#include "scene/scene.h"

namespace onlab::ui {

// A window with the plot at the scene's light elevation; `sigma` is its own slider's roughness.
void brdf_plot(const GridScene& scene, float& sigma);

} // namespace onlab::ui
