// The window's two kinds of picture: the S key's render of the grid, and --screenshot's read-back
// of the whole framebuffer.
#pragma once

#include <string>

#include "base/files.h"
#include "scene/scene.h"

namespace onlab {
class Renderer;
}

namespace onlab::ui {

// The grid drawn again and read back in linear float, written as `render` writes it (the same
// metadata); `who` is the window's description for the renderer field.
void write_grid_screenshot(Renderer& renderer, const GridScene& scene, const std::string& path,
                           const std::string& who);

// The window's back buffer as an 8-bit sRGB PNG (what the screen shows, controls included),
// staged in `outputs`. Call after the frame is drawn and before the buffers are swapped.
void write_window_framebuffer(Outputs& outputs, int width, int height, const std::string& path,
                              const std::string& who);

} // namespace onlab::ui
