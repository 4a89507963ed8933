// One frame of a scene, planned once by the scene layer: the spheres and the runs the renderer
// draws, the tables they sample, the light, the labels' boxes and the difference rows' figures,
// and what the image's metadata says. The renderer draws the plan; the labels, the figures and
// the metadata read it, rather than each asking the scene layer again.
//
// The form: a plain value (no GL type, no callback into the scene), so that whoever holds it can
// read any part, a study can put its own tables in place of the product's, and a test can check a
// plan without a context. The runs and the tables are the scene's facts the programs are made
// of (which model, which LUT switch, which reference, which sampler reads what); which program
// draws a run (render/program_key.h) and what a table becomes on the GPU stay the renderer's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lut/sin_tan_lut.h"
#include "scene/difference_stats.h"
#include "scene/label_layout.h"
#include "scene/layout.h"
#include "scene/scene.h"

namespace onlab {

// A lookup texture's texel format, named without GL (render/lut_texture.h maps it).
enum class TexelFormat { r32f, r16f, rg32f, rg16f, rgba32f, rgba16f };
const char* format_name(TexelFormat format);
size_t texel_bytes(TexelFormat format);

// A lookup table that a frame's spheres sample, as data: which of lut/'s tables, its size, the
// texel format and filter it is uploaded in, and the GLSL sampler it is bound to.
struct TableSpec {
    enum class Kind { sin_tan, full, volume }; // lut/sin_tan_lut.h, full_lut.h (2D, 3D)
    Kind kind;
    LutMapping mapping; // a sin_tan table's layout (onlab's sqrt_centred, the chapter's offset)
    int size;
    TexelFormat format;
    bool nearest; // else linear
    std::string sampler;

    size_t bytes() const;
    bool operator==(const TableSpec& o) const;
};

// The tables the product's shaders sample for these spheres, each once: onlab's sin*tan table at
// `lut_size` (a +lut simplified model), the chapter's (chapter-simple+lut), the full model's RGBA
// table (on-full+lut); R32F or RGBA32F, linear.
std::vector<TableSpec> product_tables(const std::vector<Model>& models, int lut_size);
std::vector<TableSpec> product_tables(const std::vector<SphereDraw>& spheres, int lut_size);

// Consecutive spheres shaded alike: one model (its LUT switch included), in a difference row or
// not. One program draws a run (one instanced call, for impostors); consecutive only, so that
// overlapping spheres stack in the scene's order.
struct ShadingRun {
    Model model;
    bool difference;     // |model - the plan's difference_reference| as a heat map
    size_t first, count; // FramePlan::spheres[first, first + count)
};

// A difference row: its label's text and, where planned with them, its figures.
struct DifferenceRow {
    int row;
    std::string name; // "|model - reference|"
    DifferenceStats stats;
};

struct FramePlan {
    Frame frame;
    std::vector<SphereDraw> spheres; // the grid's cells row by row, then the free spheres
    std::vector<ShadingRun> runs;
    // The grid's cells where the spheres are the grid alone and each sphere's square lies within
    // its cell, so that no two overlap (the renderer may then draw them as tiles); else none.
    std::optional<GridCells> separate_cells;
    glm::dvec3 light; // towards the light, in the camera frame
    Model difference_reference{ModelId::on_full};
    double difference_scale = 0.1;
    std::vector<TableSpec> tables;
    // The scene's values that the tiles, the user models and the metadata read.
    std::vector<double> sigmas;
    glm::dvec3 rho;
    UserParams user_params;
    std::string models_text, sigmas_text, light_text; // with_texts: as the metadata gives them
    RoughnessUnit roughness_unit = RoughnessUnit::sigma_rad;
    std::string caption;
    std::vector<DifferenceRow> difference_rows; // in row order, each once
    std::optional<FittedLabels> labels;         // where planned with a font
};

struct PlanOptions {
    // The texts a report and the metadata read (SphereDraw::why, models_text, sigmas_text,
    // light_text): built per sphere, which a timed frame does not need.
    bool with_texts = false;
    bool difference_stats = false;   // the difference rows' figures, on the double reference
    const LabelFont* font = nullptr; // the labels fitted with this font (and the figures)
};

// The scene laid out once for `frame`: the only call into the scene layer that a frame makes.
FramePlan plan_frame(const GridScene& scene, const Frame& frame, const PlanOptions& options = {});

} // namespace onlab
