// The image-quality reference of `bench`: the benchmark frame rendered on the CPU with 4 x 4
// subsamples per pixel, each the double-precision reference at its exact normal, and each
// geometry's error against it, silhouettes included.
#pragma once

#include <cstddef>
#include <vector>

#include "render/renderer.h"
#include "scene/layout.h"

namespace onlab {

// Each pixel the mean of n x n stratified subsamples (n = 4: 16 per pixel); a subsample shows
// the last sphere it falls in (the renderer's stacking order), shaded with pi * the model's
// double reference at the exact normal there (E0 = pi), or the background. Shading only: a
// difference row's heat map is not modelled. Independent of both GL geometries.
Image supersampled_reference(const std::vector<SphereDraw>& draws, const glm::dvec3& light,
                             int width, int height, int n = 4);

// |image - reference| over the pixels any sphere reaches (within one pixel of a disc; the
// background elsewhere is exact in every path), every channel; "silhouette": the pixels whose
// centre lies within one pixel of a rim, where coverage decides the value.
struct ImageError {
    double max = 0, rms = 0, silhouette_max = 0, silhouette_rms = 0;
    size_t pixels = 0, silhouette_pixels = 0;
};
ImageError image_error(const Image& image, const Image& reference,
                       const std::vector<SphereDraw>& draws);

} // namespace onlab
