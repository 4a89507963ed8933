// The BRDF plot: the paper's classic figure of radiance against view angle, for the rows' models.
#pragma once

#include "scene/scene.h"
#include "ui/controls.h"

namespace onlab::ui {

// A window with the plot at the scene's light elevation, at its own slider's roughness
// (controls.plot_sigma); below the control panel, collapsed with it on a small window.
void brdf_plot(const GridScene& scene, Controls& controls);

} // namespace onlab::ui
