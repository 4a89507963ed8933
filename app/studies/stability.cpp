// The stability measurement and its reports.
#include "studies/stability.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "base/stats.h"
#include "brdf/angle_grid.h"
#include "brdf/error_units.h"
#include "lut/lut_models.h"
#include "platform/headless.h"
#include "render/eval_gl.h"

namespace onlab {

namespace {

// One cell while it is measured, over the probes of one region and zone (indexed by the probe's
// place in the region). A non-finite value is counted apart (ErrorAccumulator keeps a NaN out of
// the max), as is a negative one; the relative error counts where the reference is at least 1e-4.
struct CellErrors {
    ErrorAccumulator abs, rel;
    size_t negative = 0;

    void add(double value, double reference, double rho, size_t probe)
    {
        if (!std::isfinite(value)) {
            abs.add(NAN, probe);
            return;
        }
        negative += value < 0;
        abs.add(error_units(value, reference, rho), probe);
        if (error_units(reference, 0, rho) >= 1e-4)
            rel.add(std::abs(value - reference) / std::abs(reference), probe);
    }
};

// The cell as reported: `values` and `references` by probe, for the worst case's.
StabilityCell cell_of(const CellErrors& e, const std::vector<Probe>& probes,
                      const std::vector<double>& values, const std::vector<double>& references)
{
    StabilityCell c;
    c.count = e.abs.count + e.abs.non_finite;
    c.non_finite = e.abs.non_finite;
    c.negative = e.negative;
    c.max_abs = e.abs.max;
    c.max_rel = e.rel.max;
    if (e.abs.count) {
        c.worst = probes[e.abs.worst];
        c.worst_value = values[e.abs.worst];
        c.worst_reference = references[e.abs.worst];
    }
    return c;
}

std::string where(const Probe& p)
{
    char buf[160];
    std::snprintf(buf, sizeof buf, "l=(%.3g,%.3g,%.9g) v=(%.3g,%.3g,%.9g) sigma=%.3g rho=%.3g",
                  p.l.x, p.l.y, p.l.z, p.v.x, p.v.y, p.v.z, p.sigma, p.rho);
    return buf;
}

} // namespace

Zone zone_of(const Probe& p)
{
    const double cos_limit = std::cos(kGrazingDeg * M_PI / 180) - 1e-12;
    return std::min(p.l_ref.z, p.v_ref.z) < cos_limit ? Zone::grazing : Zone::away;
}

StabilityReport measure_stability(const platform::HeadlessContext& context,
                                  const ShaderLibrary& library, const std::vector<Model>& models,
                                  const StabilityOptions& options)
{
    StabilityReport r;
    r.models = models;
    r.user_reference = options.user_reference;
    r.regions = extreme_regions();
    r.cpu_float.assign(models.size(), std::vector<StabilityCells>(r.regions.size()));
    r.gl = r.cpu_float;

    const SinTanLut onlab_lut = make_onlab_lut(512), chapter_lut = make_chapter_lut();
    const FullLut full_lut = make_full_lut();
    const LutTables tables{&onlab_lut, &chapter_lut, &full_lut};

    std::vector<EvalPoint> points;
    for (const Region& region : r.regions)
        for (const Probe& p : region.probes)
            points.push_back({p.l, p.v, p.sigma, p.rho});
    r.renderer = context.description();
    const auto gl_values = GlEvaluator(library, models, options.eval).evaluate(points);

    const glm::dvec3 n(0, 0, 1);
    for (size_t m = 0; m < models.size(); ++m) {
        const bool user = models[m].is_user();
        const Model reference_model =
            user ? options.user_reference : Model{models[m].id, false, {}};
        size_t k = 0; // the probe's index in gl_values, over every region
        for (size_t g = 0; g < r.regions.size(); ++g) {
            const std::vector<Probe>& probes = r.regions[g].probes;
            std::vector<double> references, cpu_values, gl_region;
            for (const Probe& p : probes) {
                references.push_back(
                    evaluate(reference_model, n, p.l_ref, p.v_ref, p.sigma, p.rho));
                cpu_values.push_back(user ? NAN
                                          : evaluate(models[m], glm::vec3(n), glm::vec3(p.l),
                                                     glm::vec3(p.v), float(p.sigma), float(p.rho),
                                                     tables));
                gl_region.push_back(gl_values[m][k++]);
            }
            CellErrors cpu[2], gpu[2];
            for (size_t i = 0; i < probes.size(); ++i) {
                if (!user) // no C++ float path: its cells stay empty
                    cpu[zone_of(probes[i])].add(cpu_values[i], references[i], probes[i].rho, i);
                gpu[zone_of(probes[i])].add(gl_region[i], references[i], probes[i].rho, i);
            }
            for (int z : {Zone::away, Zone::grazing}) {
                r.cpu_float[m][g].zone[z] = cell_of(cpu[z], probes, cpu_values, references);
                r.gl[m][g].zone[z] = cell_of(gpu[z], probes, gl_region, references);
            }
        }
    }
    return r;
}

std::string stability_markdown(const StabilityReport& r)
{
    std::string out;
    char buf[512];
    out += "Worst error of each model against the double reference of the function it implements "
           "(for a `+lut` model, the function its table approximates), in pi Lr/(rho E0) "
           "(pi Lr/E0 where rho < 1e-3); relative error where the reference is at least 1e-4. "
           "C++ float path (the same template as the double reference, instantiated for float; "
           "tables sampled as GL_LINEAR does) and GLSL (" +
           r.renderer +
           "). Each region's probes "
           "are split into \"away\" (both directions within 80 deg of the normal) and "
           "\"grazing\" (either beyond).\n\n"
           "Bounds held by tests/studies/test_stability.cpp, for every model except the chapter's "
           "literal "
           "ports: no non-finite and no negative result anywhere; exact models within 1e-5 "
           "everywhere; onlab's 512^2 sin*tan table and the full model's 256^2 RGBA table "
           "within 2.5e-3 away from grazing and 0.5 at grazing (the singular corner, where the "
           "sin*tan table holds ~1/cos and the RGBA table's entries form 0/0). The chapter's ports "
           "are measured, "
           "not bounded: where they break is the lesson (docs/chapter-errata.md).\n\n"
           "The guards, each with its reason, are in glsl/brdf/oren_nayar.glsl and "
           "app/brdf/oren_nayar.h: cosines clamped to [0, 1] (rounding, and light or view below "
           "the horizon at silhouettes); theta from atan2 of its sine |N x L| (the tangent "
           "projection's length) and N.L, not acos (no NaN above 1, full precision near the "
           "normal); cos(phi) from the projections with "
           "a 1e-30 floor on their squared lengths (the model does not depend on phi where one "
           "vanishes, since beta = 0 there); cos(theta_i) folded into tan(beta) and "
           "tan((alpha+beta)/2), whose denominators are at least cos(theta_i) (no 0 * inf); "
           "sigma^2 capped at 1e30 (sigma^2 overflows float past 1.8e19, and inf/inf is NaN); a "
           "result of exactly 0 where N.L <= 0; and the sum clamped at 0 without turning a NaN "
           "into 0.\n";
    for (const Model& m : r.models)
        if (m.is_user()) {
            out += "\nA user model (" + m.name() +
                   ") has no C++ path: its float columns say \"-\", "
                   "and its GLSL is measured against " +
                   r.user_reference.name() + "'s double reference.\n";
            break;
        }
    for (size_t g = 0; g < r.regions.size(); ++g) {
        const Region& region = r.regions[g];
        std::snprintf(buf, sizeof buf, "\n## %s\n\n%s; %zu probes.\n\n", region.name.c_str(),
                      region.what.c_str(), region.probes.size());
        out += buf;
        out +=
            "| model | zone | probes | float max abs | float max rel | GLSL max abs | GLSL max rel "
            "| non-finite (float/GLSL) | negative (float/GLSL) | GLSL worst at |\n"
            "|---|---|---|---|---|---|---|---|---|---|\n";
        for (size_t m = 0; m < r.models.size(); ++m) {
            for (int z : {Zone::away, Zone::grazing}) {
                const StabilityCell& c = r.cpu_float[m][g].zone[z];
                const StabilityCell& q = r.gl[m][g].zone[z];
                if (q.count == 0)
                    continue;
                // A user model has no float path: its float columns say "-".
                const bool has_float = c.count > 0;
                const auto f = [&](const char* format, auto value) {
                    char cell[32] = "-";
                    if (has_float)
                        std::snprintf(cell, sizeof cell, format, value);
                    return std::string(cell);
                };
                std::snprintf(
                    buf, sizeof buf,
                    "| %s | %s | %zu | %s | %s | %.3g | %.3g | %s / %zu | %s / %zu | %s |\n",
                    r.models[m].name().c_str(), z == Zone::away ? "away" : "grazing", q.count,
                    f("%.3g", c.max_abs).c_str(), f("%.3g", c.max_rel).c_str(), q.max_abs,
                    q.max_rel, f("%zu", c.non_finite).c_str(), q.non_finite,
                    f("%zu", c.negative).c_str(), q.negative, where(q.worst).c_str());
                out += buf;
            }
        }
    }
    return out;
}

std::string stability_json(const StabilityReport& r)
{
    using json = nlohmann::ordered_json;
    const auto cell = [](const StabilityCell& c) {
        return json{{"count", c.count},
                    {"non_finite", c.non_finite},
                    {"negative", c.negative},
                    {"max_abs", c.max_abs},
                    {"max_rel", c.max_rel},
                    {"worst",
                     {{"l", {c.worst.l.x, c.worst.l.y, c.worst.l.z}},
                      {"v", {c.worst.v.x, c.worst.v.y, c.worst.v.z}},
                      {"sigma", c.worst.sigma},
                      {"rho", c.worst.rho},
                      {"value", c.worst_value},
                      {"reference", c.worst_reference}}}};
    };
    json regions = json::array();
    for (size_t g = 0; g < r.regions.size(); ++g) {
        json models = json::array();
        for (size_t m = 0; m < r.models.size(); ++m)
            for (int z : {Zone::away, Zone::grazing})
                models.push_back({{"model", r.models[m].name()},
                                  {"zone", z == Zone::away ? "away" : "grazing"},
                                  {"cpu_float", cell(r.cpu_float[m][g].zone[z])},
                                  {"gl", cell(r.gl[m][g].zone[z])}});
        regions.push_back({{"region", r.regions[g].name},
                           {"what", r.regions[g].what},
                           {"probes", r.regions[g].probes.size()},
                           {"models", models}});
    }
    return json{{"renderer", r.renderer}, {"units", "pi Lr/(rho E0)"}, {"regions", regions}}.dump(
               2) +
           "\n";
}

} // namespace onlab
