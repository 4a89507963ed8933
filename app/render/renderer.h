// The forward renderer: draws a GridScene into its own multisampled float framebuffer and reads
// back linear radiance. Takes a current GL context and a size, never a window.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/gl.h"
#include "render/grid.h"
#include "render/shader_source.h"
#include "render/sphere_mesh.h"

namespace onlab {

// Linear RGB radiance (E0 = pi, so a Lambert surface facing the light shows rho), top row first.
struct Image {
    int width = 0, height = 0;
    std::vector<float> rgb; // width * height * 3
};

// What was drawn, for image metadata.
struct RenderInfo {
    std::string models, sigmas, light, renderer;
    int sphere_segments = 0;
    std::vector<std::string> luts; // the lookup textures in use: none unless a +lut row is drawn
};

class Renderer {
  public:
    static constexpr int kSamples = 4;     // MSAA for smooth silhouettes
    static constexpr float kBackground = 0.04f; // grey: an unlit limb (black) stays visible against it

    // Throws UsageError if the size is 0 or beyond what this GL allows.
    Renderer(const ShaderLibrary& library, int width, int height);

    Image render(const GridScene& scene, RenderInfo* info = nullptr);

  private:
    int width_, height_;
    gl::Program program_;
    gl::Object msaa_fbo_, msaa_color_, resolve_fbo_, resolve_color_;
    std::map<int, std::unique_ptr<SphereMesh>> meshes_; // by segment count
    gl::Object onlab_lut_, chapter_lut_;
    int onlab_lut_size_ = 0;
    std::string onlab_lut_description_, chapter_lut_description_;
};

} // namespace onlab
