// The LUT study's shader variants (app/studies/lut_study/): each layout's table is read through the
// study's own file in place of glsl/'s, so that the product's shaders hold no switch for it. A
// table read through the wrong indexing shows: the product's sqrt(1 - cos) over a table laid out
// in cos is far off.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "brdf/angle_grid.h"
#include "brdf/error_units.h"
#include "brdf/models.h"
#include "platform/headless.h"
#include "render/eval_gl.h"
#include "scene/frame_plan.h"
#include "studies/lut_study.h"
#include "support.h"

using namespace onlab;

namespace {

// The worst error of `model` away from grazing against the double `reference`, evaluated through
// `library` with `tables`.
double worst_away(const ShaderLibrary& library, const Model& model, const Model& reference,
                  const std::vector<TableSpec>& tables)
{
    std::vector<Angles> grid = dense_angle_grid();
    grid.erase(std::remove_if(grid.begin(), grid.end(), near_grazing), grid.end());
    EvalOptions options;
    options.tables = tables;
    const std::vector<float> values =
        GlEvaluator(library, {model}, options).evaluate(eval_points(grid))[0];
    double worst = 0;
    for (size_t k = 0; k < grid.size(); ++k) {
        const Angles& a = grid[k];
        const double exact = evaluate(reference, {0, 0, 1}, light_direction(a.theta_i),
                                      view_direction(a.theta_r, a.phi), a.sigma, a.rho);
        worst = std::max(worst, std::isfinite(values[k]) ? error_units(values[k], exact, a.rho)
                                                         : INFINITY);
    }
    return worst;
}

} // namespace

TEST_SUITE("studies")
{
    TEST_CASE("the LUT study's layouts: a table read through the study's own sin_tan_coords")
    {
        platform::HeadlessContext context;
        const ShaderLibrary product(test::glsl_dir());
        const ShaderLibrary cos_centred(product.root(), lut_study_shaders("cos_centred"));
        const std::vector<TableSpec> table = {{TableSpec::Kind::sin_tan, LutMapping::cos_centred,
                                               64, TexelFormat::r32f, false, "u_sin_tan_lut"}};
        const Model lut = parse_model("on-simple+lut"), exact = parse_model("on-simple");
        const double through_variant = worst_away(cos_centred, lut, exact, table);
        const double through_product = worst_away(product, lut, exact, table);
        MESSAGE("cos-centred 64^2: " << through_variant << " through the study's file, "
                                     << through_product << " through glsl/'s");
        CHECK(through_variant < 0.03); // docs/lut-study.md's figure for this table: about 0.019
        CHECK(through_product > 0.1);
    }

    TEST_CASE("the LUT study's 3D form: the study's full_lut.glsl samples the 3D table")
    {
        platform::HeadlessContext context;
        const ShaderLibrary product(test::glsl_dir());
        const ShaderLibrary volume(product.root(), lut_study_shaders("volume"));
        using K = TableSpec::Kind;
        const std::vector<TableSpec> tables = {
            product_tables(parse_model_list("on-full+lut"), 512)[0],
            {K::volume, LutMapping::sqrt_centred, 32, TexelFormat::rg32f, false, "u_full_lut_3d"}};
        const Model lut = parse_model("on-full+lut"), exact = parse_model("on-full");
        const double three_d = worst_away(volume, lut, exact, tables);
        const double two_d = worst_away(product, lut, exact, tables);
        MESSAGE("on-full+lut: " << three_d << " through the 32^3 table, " << two_d
                                << " through the product's 2D one");
        CHECK(three_d < 0.03);      // docs/lut-study.md: about 0.020 at 32^3
        CHECK(three_d > 2 * two_d); // the 2D table's 256^2: about 0.0011
    }
}
