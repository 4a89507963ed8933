// onlab check's picture: the shader's row of spheres above the closest model's, their
// |difference| as a heat map below, and the plane-of-incidence plot of both.
#pragma once

#include "brdf/models.h"
#include "gl/shader_source.h"
#include "render/eval_gl.h"
#include "render/renderer.h"

namespace onlab {

// The heat map's top, in pi Lr/(rho E0): the render command's default difference scale.
constexpr double kCheckHeatTop = 0.1;

// Needs a current GL 3.3 context. Linear RGB (E0 = pi, as Renderer::read_color gives). Both rows
// are shaded by the GL evaluator (the shader's GLSL and the closest model's), pixel by pixel at
// each pixel's normal, so that a user model needs nothing of the renderer.
Image check_image(const ShaderLibrary& library, const Model& shader, const Model& closest,
                  const EvalOptions& options);

} // namespace onlab
