// The C++ float path of the +lut models with their tables: what the GLSL computes, texture and all.
#pragma once

#include <glm/vec3.hpp>

#include "brdf/models.h"
#include "lut/full_lut.h"
#include "lut/sin_tan_lut.h"

namespace onlab {

// The lookup tables for the C++ float path of the +lut models.
struct LutTables {
    const SinTanLut* onlab = nullptr;
    const SinTanLut* chapter = nullptr;
    const FullLut* full = nullptr; // on-full+lut's and on-full-l1+lut's
};

// A +lut model samples its table from `luts` (bilinear, clamped to the edge, as the GPU does) or,
// if that table is not given, is its reference function; every other model is brdf's float path.
float evaluate(const Model& m, const glm::vec3& n, const glm::vec3& l, const glm::vec3& v,
               float sigma, float rho, const LutTables& luts);

} // namespace onlab
