// The renderer's frame: the tables in use, the per-program and per-sphere uniforms, and what was
// drawn, for --report. Its programs are in renderer_programs.cpp, its framebuffers in
// renderer_framebuffers.cpp.
#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/format.h"
#include "base/numbers.h"
#include "base/parse.h"
#include "base/watchdog.h"
#include "brdf/oren_nayar.h"
#include "render/lut_texture.h"

namespace onlab {

void Renderer::draw(const GridScene& scene, RenderInfo* info)
{
    draw(plan_frame(scene, frame(), {info != nullptr}), info);
}

void Renderer::draw(const FramePlan& plan, RenderInfo* info)
{
    load_users(plan);
    prepare_tables(plan);
    begin_frame(plan);
    FrameUse use;
    const bool tiles = options_.geometry == Geometry::impostor && plan.separate_cells &&
                       plan.separate_cells->cell_px <= options_.tile_cell_px;
    std::unique_ptr<Watchdog> dog = user_frame_watchdog(plan, tiles);
    if (options_.geometry == Geometry::impostor)
        draw_impostors(plan, tiles, use);
    else
        draw_meshes(plan, use);
    if (dog)
        glFinish(); // the frame's end is where a user shader that never returns would hang
    dog.reset();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::check_error("drawing the sphere grid");
    if (info)
        fill_info(*info, plan, use);
}

std::unique_ptr<Watchdog> Renderer::user_frame_watchdog(const FramePlan& plan, bool tiles)
{
    // The frame's programs, each once: a frame of onlab's own models costs this scan and no more.
    std::vector<ProgramKey> keys;
    for (const ShadingRun& run : plan.runs) {
        const ProgramKey key = program_key(run, plan, tiles);
        if (std::find(keys.begin(), keys.end(), key) == keys.end())
            keys.push_back(key);
    }
    if (std::none_of(keys.begin(), keys.end(), [](const ProgramKey& k) { return k.is_user(); }))
        return nullptr;
    // Every program compiled first (under its own compile limit), so that the frame's limit
    // bounds the drawing alone; the frame's user models are named, since it draws them all.
    std::string users;
    for (const ProgramKey& key : keys) {
        program_for(key);
        if (key.is_user())
            users += (users.empty() ? "" : ", ") + program_name(key);
    }
    // Worded as eval_gl's (docs/check-safety.md), naming the option that sets the bound. llvmpipe
    // has no GPU watchdog: a shader that never ends is stopped here.
    return std::make_unique<Watchdog>(options_.user_limits.eval_seconds,
                                      printable(cut_text(users, 300)) + ": one frame took over " +
                                          format_number(options_.user_limits.eval_seconds) +
                                          " s (--eval-timeout)");
}

void Renderer::draw_meshes(const FramePlan& plan, FrameUse& use)
{
    GLuint current = 0;
    for (const ShadingRun& run : plan.runs) {
        const ProgramKey key = program_key(run, plan, false);
        const SphereProgram& p = program_for(key);
        if (std::find(use.keys.begin(), use.keys.end(), key) == use.keys.end())
            use.keys.push_back(key);
        if (p.program.get() != current) { // per-frame uniforms, once per program switch
            current = p.program.get();
            glUseProgram(current);
            set_frame_uniforms(p, key, plan);
        }
        for (size_t i = run.first; i < run.first + run.count; ++i)
            draw_sphere(p, plan.spheres[i], use);
    }
}

void Renderer::prepare_tables(const FramePlan& plan)
{
    for (const TableSpec& spec : plan.tables) {
        const auto same = [&](const Table& t) { return t.spec.sampler == spec.sampler; };
        auto it = std::find_if(tables_.begin(), tables_.end(), same);
        if (it == tables_.end())
            it = tables_.insert(tables_.end(), Table{spec, upload_table(spec)});
        else if (!(it->spec == spec))
            *it = Table{spec, upload_table(spec)};
    }
    if (plan.tables.size() > size_t(kColumnSigmasUnit))
        throw std::logic_error("a frame plan names more tables than the renderer has units for");
}

const LutTexture& Renderer::table_for(const TableSpec& spec) const
{
    for (const Table& t : tables_)
        if (t.spec == spec)
            return t.texture;
    throw std::logic_error("the table for " + spec.sampler + " was not prepared");
}

void Renderer::begin_frame(const FramePlan& plan)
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
    for (size_t unit = 0; unit < plan.tables.size(); ++unit) {
        const LutTexture& t = table_for(plan.tables[unit]);
        glActiveTexture(GLenum(GL_TEXTURE0 + unit));
        glBindTexture(t.target, t.texture.get());
    }
    glActiveTexture(GL_TEXTURE0);
}

void Renderer::set_frame_uniforms(const SphereProgram& p, const ProgramKey& key,
                                  const FramePlan& plan) const
{
    if (const UserShader* user = user_of(key)) // its @params: the scene's values, else defaults
        set_user_uniforms(p.program, *user, plan.user_params);
    for (size_t unit = 0; unit < plan.tables.size(); ++unit) // -1 (a sampler it lacks): ignored
        glUniform1i(p.program.uniform(plan.tables[unit].sampler.c_str()), GLint(unit));
    glUniform2f(p.viewport_px, float(width_), float(height_));
    glUniform3f(p.light_dir, float(plan.light.x), float(plan.light.y), float(plan.light.z));
    glUniform1f(p.difference_scale, float(plan.difference_scale));
    glUniform1f(p.irradiance, float(kPi));
}

void Renderer::set_material_switches(const SphereProgram& p, const Model& model) const
{
    // Only the chapter's one program takes them as uniforms; a per-model program has them
    // constant (sphere.frag).
    if (options_.dispatch != Dispatch::uniform_switch)
        return;
    glUniform1i(p.model, static_cast<int>(model.id));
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
    MeshCount& count = use.meshes[segments];
    count.vertices = mesh->vertex_count();
    ++count.spheres;
    use.vertices_drawn += size_t(mesh->vertex_count());
}

void Renderer::fill_info(RenderInfo& info, const FramePlan& plan, const FrameUse& use) const
{
    info.models = plan.models_text;
    info.sigmas = plan.sigmas_text;
    info.light = plan.light_text;
    info.renderer = gl::renderer_string();
    info.sphere_segments =
        plan.spheres.empty() ? 0 : sphere_segments_for_radius(plan.spheres.front().radius_px);
    info.luts.clear();
    info.textures.clear();
    for (const TableSpec& spec : plan.tables) {
        const std::string& description = table_for(spec).description;
        info.luts.push_back(description);
        info.textures.push_back({description, spec.size, format_name(spec.format), spec.bytes()});
    }
    if (use.tiles) // a texture buffer: its size in texels
        info.textures.push_back({"the grid's sigmas, a column a texel (the tiles')",
                                 int(plan.sigmas.size()), "R32F", use.tile_table_bytes});
    info.programs.clear();
    for (const ProgramKey& key : use.keys)
        info.programs.push_back({program_name(key), defines_for(key)});
    fill_user_info(info, plan, use.keys);
    info.meshes.clear();
    for (const auto& [segments, count] : use.meshes)
        info.meshes.push_back({segments, count.vertices, count.spheres});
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
    info.materials = plan.spheres;
}

} // namespace onlab
