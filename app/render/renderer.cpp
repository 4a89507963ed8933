// The renderer's frame: the tables in use, the per-program and per-sphere uniforms, and what was
// drawn, for --report. Its programs are in renderer_programs.cpp, its framebuffers in
// renderer_framebuffers.cpp.
#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/format.h"
#include "base/numbers.h"
#include "base/parse.h"
#include "base/watchdog.h"
#include "brdf/oren_nayar.h"
#include "gl/lut_texture.h"

namespace onlab {

namespace {

std::string join(const std::vector<double>& v)
{
    std::ostringstream s;
    for (size_t i = 0; i < v.size(); ++i)
        s << (i ? "," : "") << v[i];
    return s.str();
}

RenderInfo::Texture texture_info(const std::string& description, int size, GLenum format)
{
    return RenderInfo::Texture{description, size, format_name(format),
                               size_t(size) * size * texel_bytes(format)};
}

} // namespace

void Renderer::draw(const GridScene& scene, RenderInfo* info)
{
    const std::vector<SphereDraw> draws =
        scene_draws(scene, {width_, height_, left_inset_px_}, info != nullptr);
    const LutUse luts = prepare_luts(scene, draws);
    begin_frame(luts);
    const glm::dvec3 light = grid_light_direction(scene);
    FrameUse use;
    const std::optional<GridCells> separate = separate_cells(scene, draws);
    const bool tiles = separate && separate->cell_px <= options_.tile_cell_px;
    std::unique_ptr<Watchdog> dog = user_frame_watchdog(scene, draws, tiles);
    if (options_.geometry == Geometry::impostor)
        draw_impostors(scene, draws, separate, tiles, light, use);
    else
        draw_meshes(scene, draws, light, use);
    if (dog)
        glFinish(); // the frame's end is where a user shader that never returns would hang
    dog.reset();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::check_error("drawing the sphere grid");
    if (info)
        fill_info(*info, scene, draws, luts, use);
}

std::unique_ptr<Watchdog> Renderer::user_frame_watchdog(const GridScene& scene,
                                                        const std::vector<SphereDraw>& draws,
                                                        bool tiles)
{
    // The frame's programs, each once: a frame of onlab's own models costs this scan and no more.
    std::vector<int> keys;
    for (const SphereDraw& d : draws) {
        const int key =
            program_key(d.model, d.difference ? &scene.difference_reference : nullptr, tiles);
        if (std::find(keys.begin(), keys.end(), key) == keys.end())
            keys.push_back(key);
    }
    if (std::none_of(keys.begin(), keys.end(), is_user_key))
        return nullptr;
    // Every program compiled first (under its own compile limit), so that the frame's limit
    // bounds the drawing alone; the frame's user models are named, since it draws them all.
    std::string users;
    for (int key : keys) {
        program_for(key);
        if (is_user_key(key))
            users += (users.empty() ? "" : ", ") + program_name(key);
    }
    // Worded as eval_gl's (docs/check-safety.md), naming the option that sets the bound. llvmpipe
    // has no GPU watchdog: a shader that never ends is stopped here.
    return std::make_unique<Watchdog>(options_.user_limits.eval_seconds,
                                      printable(cut_text(users, 300)) + ": one frame took over " +
                                          format_number(options_.user_limits.eval_seconds) +
                                          " s (--eval-timeout)");
}

void Renderer::draw_meshes(const GridScene& scene, const std::vector<SphereDraw>& draws,
                           const glm::dvec3& light, FrameUse& use)
{
    GLuint current = 0;
    for (const SphereDraw& d : draws) {
        const int key =
            program_key(d.model, d.difference ? &scene.difference_reference : nullptr, false);
        const SphereProgram& p = program_for(key);
        if (std::find(use.keys.begin(), use.keys.end(), key) == use.keys.end())
            use.keys.push_back(key);
        if (p.program.get() != current) { // per-frame uniforms, once per program switch
            current = p.program.get();
            glUseProgram(current);
            set_frame_uniforms(p, key, scene, light);
        }
        draw_sphere(p, d, use);
    }
}

Renderer::LutUse Renderer::prepare_luts(const GridScene& scene,
                                        const std::vector<SphereDraw>& draws)
{
    const auto any = [&](auto pred) { return std::any_of(draws.begin(), draws.end(), pred); };
    const LutUse use{any([](const SphereDraw& d) { return d.model.uses_onlab_lut(); }),
                     any([](const SphereDraw& d) { return d.model.uses_chapter_lut(); }),
                     any([](const SphereDraw& d) { return d.model.uses_full_lut(); })};
    // Tables are built only for the spheres that use them, and kept for the next frame.
    if (use.onlab && options_.onlab_lut && !onlab_lut_) {
        onlab_lut_ =
            upload_lut_texture(*options_.onlab_lut, options_.lut_format, options_.lut_filter);
        onlab_lut_description_ = options_.onlab_lut->description;
        onlab_lut_size_ = options_.onlab_lut->size;
        onlab_lut_format_ = options_.lut_format;
    } else if (use.onlab && !options_.onlab_lut && onlab_lut_size_ != scene.lut_size) {
        const SinTanLut lut = make_onlab_lut(scene.lut_size);
        onlab_lut_ = upload_lut_texture(lut);
        onlab_lut_size_ = scene.lut_size;
        onlab_lut_description_ = lut.description;
    }
    if (use.chapter && !chapter_lut_) {
        const SinTanLut lut = make_chapter_lut();
        chapter_lut_ = upload_lut_texture(lut);
        chapter_lut_description_ = lut.description;
        chapter_lut_size_ = lut.size;
    }
    if (use.full && !full_lut_)
        prepare_full_lut();
    return use;
}

void Renderer::prepare_full_lut()
{
    const FullLut built = options_.full_lut ? FullLut{} : make_full_lut();
    const FullLut& lut = options_.full_lut ? *options_.full_lut : built;
    full_lut_ = upload_full_lut_texture(lut, options_.full_lut_format);
    full_lut_size_ = lut.size;
    full_lut_description_ = lut.description;
    if (options_.volume_lut)
        volume_lut_ = upload_volume_lut_texture(*options_.volume_lut, options_.volume_lut_format);
}

void Renderer::begin_frame(const LutUse& luts)
{
    glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.get());
    glViewport(0, 0, width_, height_);
    const float background[4] = {kBackground, kBackground, kBackground, 1.0f};
    const float no_inputs[4] = {0, 0, 0, 0};
    glClearBufferfv(GL_COLOR, 0, background);
    if (options_.with_inputs)
        glClearBufferfv(GL_COLOR, 1, no_inputs);
    glDisable(GL_DEPTH_TEST);
    if (options_.geometry == Geometry::mesh) {
        glEnable(GL_CULL_FACE); // a convex sphere needs no depth buffer: culling hides its back
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
    } else {
        // A silhouette pixel's alpha is its coverage: blended over what is behind it (the
        // background, or an earlier sphere). Full coverage writes the shading exactly (x 1 + 0).
        glDisable(GL_CULL_FACE);
        glEnablei(GL_BLEND, 0); // draw_impostors turns it off where no quads overlap
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
        if (options_.with_inputs)
            glDisablei(GL_BLEND, 1);
    }
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, luts.onlab ? onlab_lut_.get() : 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, luts.chapter ? chapter_lut_.get() : 0);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, luts.full ? full_lut_.get() : 0);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_3D, luts.full ? volume_lut_.get() : 0);
}

void Renderer::set_frame_uniforms(const SphereProgram& p, int key, const GridScene& scene,
                                  const glm::dvec3& light) const
{
    if (const UserShader* user = user_of(key)) // its @params: the scene's values, else defaults
        set_user_uniforms(p.program, *user, scene.user_params);
    glUniform2f(p.viewport_px, float(width_), float(height_));
    glUniform3f(p.light_dir, float(light.x), float(light.y), float(light.z));
    // -1, ignored, where sphere.frag has the view a constant (the orthographic camera's); set
    // anyway for a glsl/ that keeps it a uniform (scripts/instructions.py's view_uniform).
    glUniform3f(p.view_dir, 0.0f, 0.0f, 1.0f);
    glUniform1f(p.difference_scale, float(scene.difference_scale));
    glUniform1f(p.irradiance, float(kPi));
}

void Renderer::set_material_switches(const SphereProgram& p, const Model& model) const
{
    if (options_.dispatch == Dispatch::uniform_switch)
        glUniform1i(p.model, static_cast<int>(model.id));
    // -1, ignored, where the program has the switch constant; set anyway, so that a glsl/ whose
    // sphere.frag keeps it a uniform (scripts/instructions.py's lut_uniform) draws right.
    glUniform1i(p.use_lut, model.lut ? 1 : 0);
}

void Renderer::draw_sphere(const SphereProgram& p, const SphereDraw& d, FrameUse& use)
{
    set_material_switches(p, d.model);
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
    auto& count = use.meshes[segments];
    count.first = mesh->vertex_count();
    ++count.second;
    use.vertices_drawn += size_t(mesh->vertex_count());
}

void Renderer::fill_info(RenderInfo& info, const GridScene& scene,
                         const std::vector<SphereDraw>& draws, const LutUse& luts,
                         const FrameUse& use) const
{
    info.models = join_names(scene.rows);
    info.sigmas = join(scene.sigmas);
    std::ostringstream light_text;
    light_text << "theta=" << scene.light_theta_deg << "deg phi=" << scene.light_phi_deg
               << "deg from the view axis";
    info.light = light_text.str();
    info.renderer = gl::renderer_string();
    info.sphere_segments = draws.empty() ? 0 : sphere_segments_for_radius(draws.front().radius_px);
    info.luts.clear();
    info.textures.clear();
    if (luts.onlab) {
        info.luts.push_back(onlab_lut_description_);
        info.textures.push_back(
            texture_info(onlab_lut_description_, onlab_lut_size_, onlab_lut_format_));
    }
    if (luts.chapter) {
        info.luts.push_back(chapter_lut_description_);
        info.textures.push_back(texture_info(chapter_lut_description_, chapter_lut_size_, GL_R32F));
    }
    if (luts.full) {
        info.luts.push_back(full_lut_description_);
        info.textures.push_back(
            texture_info(full_lut_description_, full_lut_size_, options_.full_lut_format));
    }
    if (use.tiles) // a texture buffer: its size in texels
        info.textures.push_back({"the grid's sigmas, a column a texel (the tiles')",
                                 int(scene.sigmas.size()), "R32F", use.tile_table_bytes});
    info.programs.clear();
    for (int key : use.keys)
        info.programs.push_back({program_name(key), defines_for(key)});
    fill_user_info(info, scene, use.keys);
    info.meshes.clear();
    for (const auto& [segments, count] : use.meshes)
        info.meshes.push_back({segments, count.first, count.second});
    info.vertices_drawn = use.vertices_drawn;
    info.draws.clear();
    for (const FrameUse::Draw& d : use.draws) // a per-model program's name says its LUT switch
        info.draws.push_back(
            {program_name(d.key) +
                 (d.lut && options_.dispatch == Dispatch::uniform_switch ? ", LUT switch on" : ""),
             d.instances});
    info.instance_bytes = use.instance_bytes;
    info.framebuffer_bytes = framebuffer_bytes();
    info.primitive = options_.geometry == Geometry::mesh ? "mesh"
                     : use.tiles                         ? "tiles"
                     : use.points                        ? "points"
                                                         : "quads";
    info.geometry = options_.geometry == Geometry::impostor
                        ? "impostor " + info.primitive +
                              (use.tiles ? ", one triangle per rectangle of a program's cells, "
                                           "the columns' sigmas a texture buffer"
                                         : ", instanced") +
                              ", analytic coverage, 1 sample " +
                              (color_format() == GL_RGBA16F ? "RGBA16F" : "RGBA32F")
                        : "tessellated mesh, one draw per sphere, " +
                              std::to_string(options_.samples) + "x MSAA RGBA32F";
    info.materials = draws;
}

} // namespace onlab
