// The renderer's sphere programs: one per model and LUT switch (or the uniform switch's one) and
// difference reference, compiled on first use; a user model's (file:PATH) in a program of its
// own, its file loaded on first use and read anew by a reload.
#include "render/renderer.h"

#include <algorithm>
#include <stdexcept>

#include "base/errors.h"
#include "base/parse.h"

namespace onlab {

namespace {

// Why a user model cannot be in the difference view, for its refusal (one line).
std::string difference_refusal(const Model& user, const char* role)
{
    return user.name() + " " + role +
           ": the difference view compiles the reference into the row's program, and a user "
           "model's program holds no onlab BRDF code (isolation, docs/user-shaders.md); compare "
           "it with `onlab compare --backend gl --models " +
           user.name() + "`";
}

} // namespace

void check_user_difference(const GridScene& scene)
{
    const bool any_row = !scene.difference_rows.empty();
    if (any_row && scene.difference_reference.is_user())
        throw UsageError(difference_refusal(scene.difference_reference, "as the reference"));
    for (int row : scene.difference_rows)
        if (row >= 0 && row < int(scene.rows.size()) && scene.rows[size_t(row)].is_user())
            throw UsageError("difference row " + std::to_string(row) + ": " +
                             difference_refusal(scene.rows[size_t(row)], "in a difference row"));
}

void Renderer::load_users(const FramePlan& plan)
{
    for (const ShadingRun& run : plan.runs) {
        const Model& model = run.model;
        if (run.difference && model.is_user())
            throw UsageError(difference_refusal(model, "in a difference row"));
        if (run.difference && plan.difference_reference.is_user())
            throw UsageError(difference_refusal(plan.difference_reference, "as the reference"));
        const auto same = [&](const UserShader& u) { return u.path == model.user_file; };
        if (model.is_user() && std::none_of(user_shaders_.begin(), user_shaders_.end(), same))
            user_shaders_.push_back(load_user_shader(model.user_file, options_.user_limits));
    }
}

ProgramKey Renderer::program_key(const ShadingRun& run, const FramePlan& plan, bool tiles) const
{
    ProgramKey key;
    key.tiles = tiles;
    if (run.model
            .is_user()) { // its own program whatever the dispatch: no switch case holds user code
        const auto same = [&](const UserShader& u) { return u.path == run.model.user_file; };
        const auto it = std::find_if(user_shaders_.begin(), user_shaders_.end(), same);
        if (it == user_shaders_.end())
            throw std::logic_error("program_key: " + run.model.name() + " was not loaded");
        key.user = int(it - user_shaders_.begin());
        return key;
    }
    if (options_.dispatch == Dispatch::per_model) {
        key.model = run.model.id;
        key.lut = run.model.lut;
    }
    if (run.difference)
        key.reference = plan.difference_reference.id;
    return key;
}

std::string Renderer::program_name(const ProgramKey& key) const
{
    if (const UserShader* user = user_of(key))
        return "file:" + user->path;
    std::string name = key.model ? Model{*key.model, key.lut}.name() : "uniform switch";
    if (key.reference)
        name += " - " + Model{*key.reference}.name();
    return name;
}

std::vector<std::string> Renderer::defines_for(const ProgramKey& key) const
{
    // A user program takes no variant of onlab's library (it has none); ONLAB_USER_MODEL is the
    // loader's.
    std::vector<std::string> defines;
    if (options_.geometry == Geometry::impostor)
        defines.push_back("ONLAB_IMPOSTOR");
    if (key.tiles)
        defines.push_back("ONLAB_TILES");
    if (key.is_user())
        return defines;
    if (key.model) {
        defines.push_back("ONLAB_MODEL " + std::to_string(int(*key.model)));
        if (Model{*key.model}.has_lut_mode()) // the switch a constant too: one side compiled
            defines.push_back(std::string("ONLAB_USE_LUT ") + (key.lut ? "1" : "0"));
    }
    if (key.reference)
        defines.push_back("ONLAB_REFERENCE_MODEL " + std::to_string(int(*key.reference)));
    return defines;
}

Renderer::SphereProgram Renderer::build_program(const ProgramKey& key,
                                                const std::vector<UserShader>& users) const
{
    const char* vertex = options_.geometry == Geometry::impostor ? "impostor.vert" : "sphere.vert";
    const UserShader* user = key.is_user() ? &users[size_t(key.user)] : nullptr;
    // A user's program compiles under its limit (gl::Program's watchdog).
    SphereProgram s{gl::Program(library_, vertex, "sphere.frag", defines_for(key), user)};
    const auto at = [&](const char* name) { return s.program.uniform(name); };
    s.viewport_px = at("onlab_viewport_px");
    s.light_dir = at("onlab_light_dir");
    s.difference_scale = at("onlab_difference_scale");
    s.irradiance = at("onlab_irradiance");
    s.model = at("onlab_model");
    s.use_lut = at("onlab_use_lut");
    s.sigma = at("onlab_sigma");
    s.r09 = at("onlab_roughness.r09");
    s.r13 = at("onlab_roughness.r13");
    s.r33 = at("onlab_roughness.r33");
    s.r57 = at("onlab_roughness.r57");
    s.fon_r = at("onlab_roughness.fon_r");
    s.fon_a = at("onlab_roughness.fon_a");
    s.rho = at("onlab_rho");
    s.center_px = at("onlab_center_px");
    s.radius_px = at("onlab_radius_px");
    s.over_background = at("onlab_over_background");
    s.points = at("onlab_points");
    s.grid = at("onlab_grid");
    s.grid_rho_columns = at("onlab_grid_rho_columns");
    // The background and the tiles' table never change: set once (the tables' samplers are set
    // per frame, to the units of the plan's tables). -1 (absent: the mesh's programs, a user's)
    // is ignored by GL.
    glUseProgram(s.program.get());
    glUniform1f(at("onlab_background"), kBackground);
    glUniform1i(at("onlab_column_sigmas"), kColumnSigmasUnit);
    glUseProgram(0);
    return s;
}

const Renderer::SphereProgram& Renderer::program_for(const ProgramKey& key)
{
    auto it = programs_.find(key);
    if (it == programs_.end())
        it = programs_.emplace(key, build_program(key, user_shaders_)).first;
    return it->second;
}

void Renderer::reload_programs()
{
    std::vector<UserShader> users; // read anew: a user's file is hot-reloaded like glsl/
    for (const UserShader& u : user_shaders_)
        users.push_back(load_user_shader(u.path, options_.user_limits)); // throws: keep the old
    std::map<ProgramKey, SphereProgram> fresh;
    for (const auto& entry : programs_)
        fresh.emplace(entry.first, build_program(entry.first, users)); // likewise
    if (present_program_)
        present_program_ =
            std::make_unique<gl::Program>(library_, "fullscreen.vert", "present.frag");
    programs_ = std::move(fresh);
    user_shaders_ = std::move(users);
}

std::vector<std::filesystem::path> Renderer::user_files() const
{
    std::vector<std::filesystem::path> files;
    for (const UserShader& u : user_shaders_)
        for (size_t id = 0; id < u.source.files.size(); ++id)
            if (u.source.is_user_file(id)) // the file given by its path; includes as named
                files.emplace_back(id == 0 ? u.path : u.source.files[id]);
    return files;
}

void Renderer::fill_user_info(RenderInfo& info, const FramePlan& plan,
                              const std::vector<ProgramKey>& keys) const
{
    info.user_programs.clear();
    for (const ProgramKey& key : keys) {
        const UserShader* user = user_of(key);
        if (!user)
            continue;
        RenderInfo::UserProgram p{program_name(key), {}, user->params, {}, {}};
        for (size_t id = 0; id < user->source.files.size(); ++id)
            if (user->source.is_user_file(id))
                p.files.push_back(user->source.display_name(id));
        for (UserParam& param : p.params) {
            const auto given = plan.user_params.find(param.name);
            p.given.push_back(given != plan.user_params.end());
            if (given != plan.user_params.end())
                param.value = given->second;
        }
        p.note = "a program of its own (ONLAB_USER_MODEL: the user's file in place of onlab's "
                 "BRDF library)";
        if (options_.dispatch == Dispatch::uniform_switch)
            p.note += "; the uniform switch holds no user code, so it is not drawn through it";
        info.user_programs.push_back(std::move(p));
    }
}

} // namespace onlab
