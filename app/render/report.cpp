// The resource report.
#include "render/report.h"

#include <nlohmann/json.hpp>

namespace onlab {

std::string render_report_json(const RenderInfo& info)
{
    using json = nlohmann::ordered_json;
    json programs = json::array(), textures = json::array(), meshes = json::array(),
         materials = json::array();
    for (const auto& p : info.programs)
        programs.push_back({{"name", p.name}, {"defines", p.defines}});
    for (const auto& t : info.textures)
        textures.push_back({{"description", t.description},
                            {"size", {t.size, t.size}},
                            {"format", t.format},
                            {"bytes", t.bytes}});
    for (const auto& m : info.meshes)
        meshes.push_back(
            {{"segments", m.segments}, {"vertices", m.vertices}, {"spheres", m.spheres}});
    json draws = json::array();
    size_t texture_bytes = 0;
    for (const auto& t : info.textures)
        texture_bytes += t.bytes;
    for (const auto& d : info.draws)
        draws.push_back({{"program", d.program}, {"instances", d.instances}});
    for (const SphereDraw& d : info.materials)
        materials.push_back({{"model", d.model.name()},
                             {"sigma", d.sigma},
                             {"rho", {d.rho.x, d.rho.y, d.rho.z}},
                             {"radius_px", d.radius_px},
                             {"why", d.why}});
    json users = json::array();
    for (const auto& u : info.user_programs) {
        json params = json::array();
        for (size_t k = 0; k < u.params.size(); ++k)
            params.push_back(
                {{"name", u.params[k].name},
                 {"value", u.params[k].value},
                 {"given", bool(u.given[k])},
                 {"range", {u.params[k].min, u.params[k].max}},
                 {"declared", u.params[k].file + ":" + std::to_string(u.params[k].line)}});
        users.push_back(
            {{"model", u.model}, {"files", u.files}, {"params", params}, {"program", u.note}});
    }
    json out{{"renderer", info.renderer}, {"programs", programs}};
    if (!users.empty()) // only where a user model was drawn: built-in reports stay as they were
        out["user_programs"] = users;
    out["textures"] = textures;
    out["geometry"] = info.geometry;
    out["draws"] = draws;
    out["meshes"] = meshes;
    out["vertices_drawn"] = info.vertices_drawn;
    out["bytes"] = {{"instances", info.instance_bytes},
                    {"textures", texture_bytes},
                    {"framebuffers", info.framebuffer_bytes}};
    out["spheres"] = info.materials.size();
    out["materials"] = materials;
    return out.dump(2) + "\n";
}

} // namespace onlab
