// onlab check's picture: the shader's row of spheres above the closest model's, their
// |difference| as a heat map below, labelled as `onlab render` labels its grid, and the
// plane-of-incidence plot of both.
#pragma once

#include "brdf/models.h"
#include "gl/shader_source.h"
#include "render/eval_gl.h"
#include "render/renderer.h"
#include "scene/label_layout.h"
#include "scene/scene.h"

namespace onlab {

// The heat map's top, in pi Lr/(rho E0): the render command's default difference scale.
constexpr double kCheckHeatTop = 0.1;
// The picture's width, and the height of its grid (the plot goes below it).
constexpr int kCheckWidth = 960, kCheckGridHeight = 470;
// The grid's rows: the shader, the closest model, and the shader's |difference| from it.
constexpr int kCheckDifferenceRow = 2;

// The grid as a scene, for the layout and the labels: rows {shader, closest, shader} with the
// last a difference row against `closest`, the sigmas by column, render's default light, labels.
GridScene check_scene(const Model& shader, const Model& closest);

// The picture and what its labels were fitted from, for the tests.
struct CheckPicture {
    Image image;     // the grid (the top kCheckGridHeight rows) above the plot
    GridScene scene; // check_scene
    Frame grid;      // the grid's part of the image, which the labels were fitted to
    FittedLabels labels;
    DifferenceStats difference; // the difference row's max and RMS, in pi Lr/(rho E0)
};

// Needs a current GL 3.3 context. Linear RGB (E0 = pi, as Renderer::read_color gives). Every
// sphere is shaded by the GL evaluator (the shader's GLSL and the closest model's), pixel by
// pixel at each pixel's normal, so that a user model needs nothing of the renderer nor of the
// C++ reference (it has none); the difference row's figures come from the same values.
CheckPicture check_picture(const ShaderLibrary& library, const Model& shader, const Model& closest,
                           const EvalOptions& options);
Image check_image(const ShaderLibrary& library, const Model& shader, const Model& closest,
                  const EvalOptions& options);

} // namespace onlab
