// The +lut models' float path: brdf's LUT forms given the tables' samplers.
#include "lut/lut_models.h"

#include "brdf/oren_nayar.h"

namespace onlab {

float evaluate(const Model& m, const glm::vec3& n, const glm::vec3& l, const glm::vec3& v,
               float sigma, float rho, const LutTables& luts)
{
    if (m.uses_onlab_lut() && luts.onlab) {
        return clamp_nonnegative(brdf::on_simple_lut(n, l, v, brdf::on_roughness(sigma), rho,
                                                     m.id == ModelId::on_simple_057,
                                                     LutSampler(*luts.onlab)));
    }
    if (m.uses_chapter_lut() && luts.chapter)
        return clamp_nonnegative(
            brdf::chapter_simple_lut(n, l, v, sigma, rho, LutSampler(*luts.chapter)));
    if (m.uses_full_lut() && luts.full) {
        float l1, l2;
        brdf::on_full_lut_terms(n, l, v, brdf::on_roughness(sigma), rho, FullLutSampler(*luts.full),
                                l1, l2);
        return clamp_nonnegative(m.id == ModelId::on_full ? l1 + l2 : l1);
    }
    return evaluate(m, n, l, v, sigma, rho);
}

} // namespace onlab
