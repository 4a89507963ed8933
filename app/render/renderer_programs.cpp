// The renderer's sphere programs: one per model and LUT switch (or the uniform switch's one) and
// difference reference, compiled on first use; a user model's (file:PATH) in a program of its
// own, its file loaded on first use and read anew by a reload.
#include "render/renderer.h"

#include <algorithm>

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

int Renderer::program_key(const Model& model, const Model* reference, bool tiles)
{
    const int tile = tiles ? kTileKey : 0;
    if (reference && model.is_user())
        throw UsageError(difference_refusal(model, "in a difference row"));
    if (reference && reference->is_user())
        throw UsageError(difference_refusal(*reference, "as the reference"));
    if (model.is_user()) { // its own program whatever the dispatch: no switch case holds user code
        const auto same = [&](const UserShader& u) { return u.path == model.user_file; };
        auto it = std::find_if(user_shaders_.begin(), user_shaders_.end(), same);
        if (it == user_shaders_.end()) {
            user_shaders_.push_back(load_user_shader(model.user_file, options_.user_limits));
            it = user_shaders_.end() - 1;
        }
        return kUserKey + int(it - user_shaders_.begin()) + tile;
    }
    const bool per_model = options_.dispatch == Dispatch::per_model;
    int key = per_model ? static_cast<int>(model.id) : 99;
    if (reference)
        key += 100 * (static_cast<int>(reference->id) + 1);
    if (per_model && model.lut)
        key += kLutKey;
    return key + tile;
}

std::string Renderer::program_name(int tile_key) const
{
    if (const UserShader* user = user_of(tile_key))
        return "file:" + user->path;
    const int key = untiled(tile_key);
    const int model = key % 100, reference = (key % kLutKey) / 100 - 1;
    std::string name =
        model == 99 ? "uniform switch" : Model{ModelId(model), key >= kLutKey}.name();
    if (reference >= 0)
        name += " - " + Model{ModelId(reference)}.name();
    return name;
}

std::vector<std::string> Renderer::defines_for(int tile_key) const
{
    // A user program takes no variant of onlab's library (it has none); ONLAB_USER_MODEL is the
    // loader's.
    std::vector<std::string> defines =
        is_user_key(tile_key) ? std::vector<std::string>{} : options_.defines;
    if (options_.geometry == Geometry::impostor)
        defines.push_back("ONLAB_IMPOSTOR");
    if (tile_key != untiled(tile_key))
        defines.push_back("ONLAB_TILES");
    if (is_user_key(tile_key))
        return defines;
    const int key = untiled(tile_key);
    const int model = key % 100, reference = (key % kLutKey) / 100 - 1;
    if (model != 99 && options_.dispatch == Dispatch::per_model) {
        defines.push_back("ONLAB_MODEL " + std::to_string(model));
        if (Model{ModelId(model)}.has_lut_mode()) // the switch a constant too: one side compiled
            defines.push_back(std::string("ONLAB_USE_LUT ") + (key >= kLutKey ? "1" : "0"));
    }
    if (reference >= 0)
        defines.push_back("ONLAB_REFERENCE_MODEL " + std::to_string(reference));
    return defines;
}

Renderer::SphereProgram Renderer::build_program(int key, const std::vector<UserShader>& users) const
{
    const char* vertex = options_.geometry == Geometry::impostor ? "impostor.vert" : "sphere.vert";
    const UserShader* user = is_user_key(key) ? &users[size_t(untiled(key) - kUserKey)] : nullptr;
    // A user's program compiles under its limit (gl::Program's watchdog).
    SphereProgram s{gl::Program(library_, vertex, "sphere.frag", defines_for(key), user)};
    const auto at = [&](const char* name) { return s.program.uniform(name); };
    s.viewport_px = at("onlab_viewport_px");
    s.light_dir = at("onlab_light_dir");
    s.view_dir = at("onlab_view_dir");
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
    // The samplers' texture units and the background never change: set once. -1 (absent: the
    // mesh's programs, a user's, one without ONLAB_FULL_LUT_3D) is ignored by GL.
    glUseProgram(s.program.get());
    glUniform1f(at("onlab_background"), kBackground);
    glUniform1i(at("u_sin_tan_lut"), 0);
    glUniform1i(at("u_chapter_lut"), 1);
    glUniform1i(at("u_full_lut"), 2);
    glUniform1i(at("u_full_lut_3d"), 3);
    glUniform1i(at("onlab_column_sigmas"), 4);
    glUseProgram(0);
    return s;
}

const Renderer::SphereProgram& Renderer::program_for(int key)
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
    std::map<int, SphereProgram> fresh;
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

void Renderer::fill_user_info(RenderInfo& info, const GridScene& scene,
                              const std::vector<int>& keys) const
{
    info.user_programs.clear();
    for (int key : keys) {
        const UserShader* user = user_of(key);
        if (!user)
            continue;
        RenderInfo::UserProgram p{program_name(key), {}, user->params, {}, {}};
        for (size_t id = 0; id < user->source.files.size(); ++id)
            if (user->source.is_user_file(id))
                p.files.push_back(user->source.display_name(id));
        for (UserParam& param : p.params) {
            const auto given = scene.user_params.find(param.name);
            p.given.push_back(given != scene.user_params.end());
            if (given != scene.user_params.end())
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
