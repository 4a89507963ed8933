// Screenshots: the grid's render (a PNG like `onlab render`'s) and the raw framebuffer read-back.
#include "ui/screenshots.h"

#include <vector>

#include "gl/gl.h"
#include "render/image_output.h"
#include "render/renderer.h"

namespace onlab::ui {

void write_grid_screenshot(Renderer& renderer, const GridScene& scene, const std::string& path,
                           const std::string& who)
{
    RenderInfo info;
    renderer.draw(scene, &info);
    write_image(renderer.read_color(), path,
                {{"models", info.models},
                 {"sigmas", info.sigmas},
                 {"light", info.light},
                 {"renderer", who}});
}

void write_window_framebuffer(Outputs& outputs, int width, int height, const std::string& path,
                              const std::string& who)
{
    std::vector<unsigned char> rgb(size_t(width) * height * 3);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1); // rows of width * 3 bytes, no padding to 4
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    write_srgb8_png(outputs, width, height, rgb, path,
                    {{"renderer", who}, {"source", "onlab window"}});
}

} // namespace onlab::ui
