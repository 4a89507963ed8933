// `--report PATH` of render and window: what a frame created and why, as JSON.
#pragma once

#include <string>

#include "render/renderer.h"

namespace onlab {

// {"programs": [{name, defines}], "user_programs": [...], "textures": [{description, size,
//  bytes}], "meshes": [...], "vertices_drawn", "spheres", "materials": [{model, sigma, rho, why}]}
// "user_programs" only where a user model (file:PATH) was drawn: [{model, files, params: [{name,
// value, given, range, declared}], program}].
std::string render_report_json(const RenderInfo& info);

} // namespace onlab
