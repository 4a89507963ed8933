// The grid's labels drawn into a headless image (`onlab render --labels`), with OpenImageIO's
// text rendering and Debian's DejaVu Sans. The window draws the same labels with Dear ImGui.
#pragma once

#include "scene/scene.h"
#include "render/renderer.h"

namespace onlab {

// Throws EnvironmentError if the font is missing (fonts-dejavu-core).
void draw_labels(Image& image, const GridScene& scene);

} // namespace onlab
