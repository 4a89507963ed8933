// Forward rendering of the sphere grid.
#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "brdf/oren_nayar.h"
#include "base/errors.h"
#include "gl/lut_texture.h"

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
void check_memory(int width, int height, int samples, bool with_inputs)
{
    const double pixels = double(width) * height;
    // RGBA32F: the drawn samples, the resolve, the inputs target, the read-back and the RGB image
    const double bytes =
        pixels * (16.0 * samples + (samples > 1 ? 16 : 0) + (with_inputs ? 16 : 0) + 16 + 12);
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

std::string join(const std::vector<double>& v)
{
    std::ostringstream s;
    for (size_t i = 0; i < v.size(); ++i)
        s << (i ? "," : "") << v[i];
    return s.str();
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

gl::Object framebuffer(std::initializer_list<GLuint> colors, const char* what, int width,
                       int height)
{
    gl::Object fbo = gl::make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    std::vector<GLenum> buffers;
    for (GLuint c : colors) {
        const GLenum attachment = GL_COLOR_ATTACHMENT0 + GLenum(buffers.size());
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

} // namespace

Renderer::Renderer(const ShaderLibrary& library, int width, int height, RenderOptions options)
    : library_(library), width_(width), height_(height), options_(options)
{
    if (options.with_inputs && options.samples != 1)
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
    check_size(width, height);
    check_memory(width, height, options.samples, options.with_inputs);
    draw_color_ = float_renderbuffer(options.samples, width, height);
    if (options.with_inputs) {
        inputs_color_ = float_renderbuffer(1, width, height);
        draw_fbo_ = framebuffer({draw_color_.get(), inputs_color_.get()}, "RGBA32F colour + inputs",
                                width, height);
    } else {
        draw_fbo_ = framebuffer({draw_color_.get()}, "RGBA32F colour", width, height);
    }
    if (options.samples > 1) {
        // A texture, not a renderbuffer: the window's present pass samples it.
        resolve_texture_ = gl::make_texture();
        glBindTexture(GL_TEXTURE_2D, resolve_texture_.get());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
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

Renderer::SphereProgram Renderer::build_program(int key) const
{
    SphereProgram s{gl::Program(library_, "sphere.vert", "sphere.frag", defines_for(key))};
    const auto at = [&](const char* name) { return s.program.uniform(name); };
    s.viewport_px = at("u_viewport_px");
    s.light_dir = at("u_light_dir");
    s.view_dir = at("u_view_dir");
    s.difference_scale = at("u_difference_scale");
    s.irradiance = at("u_irradiance");
    s.model = at("u_model");
    s.use_lut = at("u_use_lut");
    s.sigma = at("u_sigma");
    s.r09 = at("u_roughness.r09");
    s.r13 = at("u_roughness.r13");
    s.r33 = at("u_roughness.r33");
    s.r57 = at("u_roughness.r57");
    s.fon_r = at("u_roughness.fon_r");
    s.fon_a = at("u_roughness.fon_a");
    s.rho = at("u_rho");
    s.center_px = at("u_center_px");
    s.radius_px = at("u_radius_px");
    // The samplers' texture units never change: set once.
    glUseProgram(s.program.get());
    glUniform1i(at("u_sin_tan_lut"), 0);
    glUniform1i(at("u_chapter_lut"), 1);
    glUseProgram(0);
    return s;
}

int Renderer::program_key(const Model& model, const Model* reference) const
{
    int key = options_.dispatch == Dispatch::per_model ? static_cast<int>(model.id) : 99;
    if (reference)
        key += 100 * (static_cast<int>(reference->id) + 1);
    return key;
}

const Renderer::SphereProgram& Renderer::program_for(int key)
{
    auto it = programs_.find(key);
    if (it == programs_.end())
        it = programs_.emplace(key, build_program(key)).first;
    return it->second;
}

void Renderer::reload_programs()
{
    std::map<int, SphereProgram> fresh;
    for (const auto& entry : programs_)
        fresh.emplace(entry.first, build_program(entry.first)); // throws: keep the old ones
    if (present_program_)
        present_program_ =
            std::make_unique<gl::Program>(library_, "fullscreen.vert", "present.frag");
    programs_ = std::move(fresh);
}

void Renderer::present()
{
    // The image is shown from the resolve texture, which only a multisampled renderer has (the
    // window always asks for 4 samples).
    if (!resolve_texture_)
        throw std::logic_error("Renderer::present needs samples > 1");
    if (!present_program_) {
        present_program_ =
            std::make_unique<gl::Program>(library_, "fullscreen.vert", "present.frag");
        present_vao_ = gl::make_vertex_array();
    }
    if (options_.samples > 1) {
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
    glBindTexture(GL_TEXTURE_2D, resolve_texture_.get());
    glBindVertexArray(present_vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    gl::check_error("presenting the image");
}

std::vector<std::string> Renderer::defines_for(int key) const
{
    std::vector<std::string> defines = options_.defines;
    const int model = key % 100, reference = key / 100 - 1;
    if (model != 99 && options_.dispatch == Dispatch::per_model)
        defines.push_back("ONLAB_MODEL " + std::to_string(model));
    if (reference >= 0)
        defines.push_back("ONLAB_REFERENCE_MODEL " + std::to_string(reference));
    return defines;
}

void Renderer::draw(const GridScene& scene, RenderInfo* info)
{
    const std::vector<SphereDraw> draws = scene_draws(scene, {width_, height_, left_inset_px_}, info != nullptr);
    const auto any = [&](auto pred) { return std::any_of(draws.begin(), draws.end(), pred); };
    const bool need_onlab_lut = any([](const SphereDraw& d) { return d.model.uses_onlab_lut(); });
    const bool need_chapter_lut =
        any([](const SphereDraw& d) { return d.model.uses_chapter_lut(); });
    // Tables are built only for the spheres that use them, and kept for the next frame.
    if (need_onlab_lut && options_.onlab_lut && !onlab_lut_) {
        onlab_lut_ =
            upload_lut_texture(*options_.onlab_lut, options_.lut_format, options_.lut_filter);
        onlab_lut_description_ = options_.onlab_lut->description;
        onlab_lut_size_ = options_.onlab_lut->size;
        onlab_lut_format_ = options_.lut_format;
    } else if (need_onlab_lut && !options_.onlab_lut && onlab_lut_size_ != scene.lut_size) {
        const SinTanLut lut = make_onlab_lut(scene.lut_size);
        onlab_lut_ = upload_lut_texture(lut);
        onlab_lut_size_ = scene.lut_size;
        onlab_lut_description_ = lut.description;
    }
    if (need_chapter_lut && !chapter_lut_) {
        const SinTanLut lut = make_chapter_lut();
        chapter_lut_ = upload_lut_texture(lut);
        chapter_lut_description_ = lut.description;
        chapter_lut_size_ = lut.size;
    }

    glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.get());
    glViewport(0, 0, width_, height_);
    const float background[4] = {kBackground, kBackground, kBackground, 1.0f};
    const float no_inputs[4] = {0, 0, 0, 0};
    glClearBufferfv(GL_COLOR, 0, background);
    if (options_.with_inputs)
        glClearBufferfv(GL_COLOR, 1, no_inputs);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE); // a convex sphere needs no depth buffer: culling hides its back
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, need_onlab_lut ? onlab_lut_.get() : 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, need_chapter_lut ? chapter_lut_.get() : 0);

    const glm::dvec3 light = grid_light_direction(scene);
    std::vector<int> keys_used;
    std::map<int, std::pair<int, int>> mesh_use; // segments -> (vertices, spheres)
    size_t vertices_drawn = 0;
    GLuint current = 0;
    for (const SphereDraw& d : draws) {
        const int key = program_key(d.model, d.difference ? &scene.difference_reference : nullptr);
        const SphereProgram& p = program_for(key);
        if (std::find(keys_used.begin(), keys_used.end(), key) == keys_used.end())
            keys_used.push_back(key);
        if (p.program.get() != current) { // per-frame uniforms, once per program switch
            current = p.program.get();
            glUseProgram(current);
            glUniform2f(p.viewport_px, float(width_), float(height_));
            glUniform3f(p.light_dir, float(light.x), float(light.y), float(light.z));
            glUniform3f(p.view_dir, 0.0f, 0.0f, 1.0f);
            glUniform1f(p.difference_scale, float(scene.difference_scale));
            glUniform1f(p.irradiance, float(M_PI));
        }
        if (options_.dispatch == Dispatch::uniform_switch)
            glUniform1i(p.model, static_cast<int>(d.model.id));
        glUniform1i(p.use_lut, d.model.lut ? 1 : 0);
        glUniform1f(p.sigma, float(d.sigma));
        // The sigma-dependent constants, once per material here rather than per fragment.
        const brdf::Roughness<double> r = brdf::on_roughness(d.sigma);
        glUniform1f(p.r09, float(r.r09));
        glUniform1f(p.r13, float(r.r13));
        glUniform1f(p.r33, float(r.r33));
        glUniform1f(p.r57, float(r.r57));
        glUniform1f(p.fon_r, float(r.fon_r));
        glUniform1f(p.fon_a, float(r.fon_a));
        glUniform3f(p.rho, float(d.rho.x), float(d.rho.y), float(d.rho.z));
        glUniform2f(p.center_px, float(d.center_px.x), float(d.center_px.y));
        glUniform1f(p.radius_px, float(d.radius_px));
        // Tessellation per sphere, from its size on screen.
        const int segments = sphere_segments_for_radius(d.radius_px);
        auto& mesh = meshes_[segments];
        if (!mesh)
            mesh = std::make_unique<SphereMesh>(segments);
        mesh->draw();
        auto& use = mesh_use[segments];
        use.first = mesh->vertex_count();
        ++use.second;
        vertices_drawn += size_t(mesh->vertex_count());
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::check_error("drawing the sphere grid");

    if (info) {
        info->models = join_names(scene.rows);
        info->sigmas = join(scene.sigmas);
        std::ostringstream light_text;
        light_text << "theta=" << scene.light_theta_deg << "deg phi=" << scene.light_phi_deg
                   << "deg from the view axis";
        info->light = light_text.str();
        info->renderer = gl::renderer_string();
        info->sphere_segments =
            draws.empty() ? 0 : sphere_segments_for_radius(draws.front().radius_px);
        info->luts.clear();
        info->textures.clear();
        const auto texture = [](const std::string& description, int size, GLenum format) {
            const bool half = format == GL_R16F;
            return RenderInfo::Texture{description, size, half ? "R16F" : "R32F",
                                       size_t(size) * size * (half ? 2 : 4)};
        };
        if (need_onlab_lut) {
            info->luts.push_back(onlab_lut_description_);
            info->textures.push_back(
                texture(onlab_lut_description_, onlab_lut_size_, onlab_lut_format_));
        }
        if (need_chapter_lut) {
            info->luts.push_back(chapter_lut_description_);
            info->textures.push_back(
                texture(chapter_lut_description_, chapter_lut_size_, GL_R32F));
        }
        info->programs.clear();
        for (int key : keys_used) {
            const int model = key % 100, reference = key / 100 - 1;
            std::string name = model == 99 ? "uniform switch" : Model{ModelId(model)}.name();
            if (reference >= 0)
                name += " - " + Model{ModelId(reference)}.name();
            info->programs.push_back({name, defines_for(key)});
        }
        info->meshes.clear();
        for (const auto& [segments, use] : mesh_use)
            info->meshes.push_back({segments, use.first, use.second});
        info->vertices_drawn = vertices_drawn;
        info->materials = draws;
    }
}

Image Renderer::read_color()
{
    if (options_.samples > 1) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.get());
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.get());
    } else {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());
    }
    glReadBuffer(GL_COLOR_ATTACHMENT0);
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
    std::vector<float> rgba(static_cast<size_t>(width_) * height_ * 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data()); // bottom-up rows
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::check_error("reading the shading inputs back");
    return rgba;
}

} // namespace onlab
