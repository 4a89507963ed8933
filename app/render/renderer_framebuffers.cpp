// The renderer's framebuffers: their allocation (with the size and memory refused up front), the
// read-back of colour and shading inputs, and the present pass that shows the image in a window.
#include "render/renderer.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "base/errors.h"
#include "render/lut_texture.h"

namespace onlab {

namespace {

void check_size(int width, int height)
{
    GLint max_rb = 0, max_tex = 0, dims[2] = {0, 0};
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_tex);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    const int limit = std::min({max_rb, max_tex, dims[0], dims[1]});
    if (width < 1 || height < 1 || width > limit || height > limit)
        throw UsageError(std::to_string(width) + "x" + std::to_string(height) +
                         ": each side must be 1 to " + std::to_string(limit) +
                         " (this GL's largest framebuffer)");
}

// MemAvailable from /proc/meminfo, in bytes (0 if unknown).
double available_memory_bytes()
{
    std::ifstream in("/proc/meminfo");
    std::string key;
    double kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit)
        if (key == "MemAvailable:")
            return kib * 1024;
    return 0;
}

// Refuses up front a size whose framebuffers and read-back would need more memory than the
// machine has, with the figure, rather than failing inside the driver.
void check_memory(int width, int height, size_t framebuffer_bytes)
{
    // The framebuffers (Renderer::framebuffer_bytes), then the RGBA32F read-back and the RGB image.
    const double bytes = double(framebuffer_bytes) + double(width) * height * (16 + 12);
    const double available = available_memory_bytes();
    if (available > 0 && bytes > 0.9 * available) {
        char text[200];
        std::snprintf(text, sizeof text,
                      "%dx%d: needs %.1f GiB for its framebuffers and read-back; this "
                      "machine has %.1f GiB available",
                      width, height, bytes / (1 << 30), available / (1 << 30));
        throw UsageError(text);
    }
}

gl::Object float_renderbuffer(int samples, int width, int height)
{
    gl::Object rb = gl::make_renderbuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, rb.get());
    if (samples > 1)
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA32F, width, height);
    else
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
    return rb;
}

// A single-sampled float texture (RGBA32F or RGBA16F): what the present pass samples.
gl::Object float_texture(int width, int height, GLenum format)
{
    gl::Object texture = gl::make_texture();
    glBindTexture(GL_TEXTURE_2D, texture.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(format), width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    return texture;
}

// A framebuffer of the colour attachments: `texture_first` if the first is a texture.
gl::Object framebuffer(std::initializer_list<GLuint> colors, bool texture_first,
                       const std::string& what, int width, int height)
{
    gl::Object fbo = gl::make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    std::vector<GLenum> buffers;
    for (GLuint c : colors) {
        const GLenum attachment = GL_COLOR_ATTACHMENT0 + GLenum(buffers.size());
        if (buffers.empty() && texture_first)
            glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, c, 0);
        else
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, c);
        buffers.push_back(attachment);
    }
    glDrawBuffers(GLsizei(buffers.size()), buffers.data());
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        // Within GL's stated limits, but more than this driver allocates (llvmpipe caps one
        // resource's size): a property of the size asked for.
        throw UsageError(std::to_string(width) + "x" + std::to_string(height) +
                         ": this GL could not allocate the " + what +
                         " framebuffer that large; try a smaller size");
    return fbo;
}

// Waits for every queued draw before a read-back. glReadPixels should, but llvmpipe (Mesa 22.3)
// asks its queued scenes in order whether they use the texture and takes the first answer: where
// the present pass sampled it before the last draw wrote it, "read" hides "written", and the read
// does not wait (tiles read only cleared: the test "a frame read back after the present pass").
void finish_before_reading() { glFinish(); }

} // namespace

Renderer::Renderer(const ShaderLibrary& library, int width, int height, RenderOptions options)
    : library_(library), width_(width), height_(height), options_(options)
{
    if (options.with_inputs && samples() != 1)
        throw std::logic_error("Renderer: with_inputs needs samples = 1");
    allocate();
}

void Renderer::resize(int width, int height)
{
    width_ = width;
    height_ = height;
    allocate();
}

void Renderer::allocate()
{
    const int width = width_, height = height_;
    const RenderOptions& options = options_;
    const int samples = this->samples();
    check_size(width, height);
    check_memory(width, height, framebuffer_bytes());
    // Single-sampled, the drawn target is a texture that the present pass samples directly.
    const bool texture = samples == 1;
    const std::string colour = format_name(color_format());
    draw_color_ = texture ? float_texture(width, height, color_format())
                          : float_renderbuffer(samples, width, height);
    if (options.with_inputs) {
        inputs_color_ = float_renderbuffer(1, width, height);
        draw_fbo_ = framebuffer({draw_color_.get(), inputs_color_.get()}, texture,
                                colour + " colour + RGBA32F inputs", width, height);
    } else {
        draw_fbo_ = framebuffer({draw_color_.get()}, texture, colour + " colour", width, height);
    }
    resolve_texture_ = gl::Object();
    resolve_fbo_ = gl::Object();
    if (samples > 1) {
        // A texture, not a renderbuffer: the window's present pass samples it.
        resolve_texture_ = float_texture(width, height, GL_RGBA32F);
        resolve_fbo_ = gl::make_framebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.get());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                               resolve_texture_.get(), 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw UsageError(std::to_string(width) + "x" + std::to_string(height) +
                             ": this GL could not allocate the RGBA32F resolve texture that large");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::check_error("creating the framebuffers");
}

size_t Renderer::framebuffer_bytes() const
{
    const size_t pixels = size_t(width_) * height_;
    const size_t color = texel_bytes(color_format());
    return pixels *
           (color * samples() + (samples() > 1 ? 16 : 0) + (options_.with_inputs ? 16 : 0));
}

void Renderer::present()
{
    // The image is shown from the resolve texture (multisampled) or the drawn texture itself.
    if (!present_program_) {
        present_program_ =
            std::make_unique<gl::Program>(library_, "fullscreen.vert", "present.frag");
        present_vao_ = gl::make_vertex_array();
    }
    if (samples() > 1) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.get());
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width_, height_);
    glDisable(GL_CULL_FACE);
    glUseProgram(present_program_->get());
    glUniform1i(present_program_->uniform("u_image"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, samples() > 1 ? resolve_texture_.get() : draw_color_.get());
    glBindVertexArray(present_vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    gl::check_error("presenting the image");
}

Image Renderer::read_color()
{
    if (samples() > 1) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.get());
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.get());
    } else {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());
    }
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    finish_before_reading();
    std::vector<float> rgba(static_cast<size_t>(width_) * height_ * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::check_error("reading the image back");

    Image image;
    image.width = width_;
    image.height = height_;
    image.rgb.resize(static_cast<size_t>(width_) * height_ * 3);
    for (int y = 0; y < height_; ++y) { // GL's rows run bottom-up
        const float* src = &rgba[static_cast<size_t>(height_ - 1 - y) * width_ * 4];
        float* dst = &image.rgb[static_cast<size_t>(y) * width_ * 3];
        for (int x = 0; x < width_; ++x)
            for (int c = 0; c < 3; ++c)
                dst[3 * x + c] = src[4 * x + c];
    }
    return image;
}

std::vector<float> Renderer::read_inputs()
{
    if (!options_.with_inputs)
        throw std::logic_error("Renderer: read_inputs without with_inputs");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    finish_before_reading();
    std::vector<float> rgba(static_cast<size_t>(width_) * height_ * 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data()); // bottom-up rows
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::check_error("reading the shading inputs back");
    return rgba;
}

} // namespace onlab
