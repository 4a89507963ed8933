// The labels drawn into a headless image (`onlab render --labels`): the layout fitted by
// scene/label_layout.h, with OpenImageIO's text rendering and Debian's DejaVu Sans, and each
// difference row's colour bar in the heat map's colours. The window draws the same layout with
// Dear ImGui.
#pragma once

#include "render/renderer.h"
#include "scene/label_layout.h"
#include "scene/scene.h"

namespace onlab {

// DejaVu Sans, where Debian's fonts-dejavu-core puts it; require_label_font throws
// EnvironmentError if it is not there.
const char* label_font_path();
void require_label_font();

// The font as `render` measures and draws it for an image of width x height: 45% of the top
// label band, at least 11 px, shrinking to 8 px. Throws EnvironmentError if the font is missing.
LabelFont render_label_font(int width, int height);

// The labels `render` draws for the scene in an image of width x height, the difference rows'
// figures from `stats` (by default difference_stats: a caller that also writes the figures into
// the metadata passes the ones it computed, so that they are computed once).
FittedLabels render_labels(const GridScene& scene, int width, int height,
                           const StatsOfRow& stats = {});

// Draws fitted labels into the image: white text, the colour bars, and for a saturated row a
// white triangle past its bar's top.
void draw_labels(Image& image, const FittedLabels& fitted);

} // namespace onlab
