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
    return json{{"renderer", info.renderer},
                {"programs", programs},
                {"textures", textures},
                {"geometry", info.geometry},
                {"draws", draws},
                {"meshes", meshes},
                {"vertices_drawn", info.vertices_drawn},
                {"bytes",
                 {{"instances", info.instance_bytes},
                  {"textures", texture_bytes},
                  {"framebuffers", info.framebuffer_bytes}}},
                {"spheres", info.materials.size()},
                {"materials", materials}}
               .dump(2) +
           "\n";
}

} // namespace onlab
