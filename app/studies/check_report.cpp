// onlab check's report as Markdown (a figure a line) and JSON.
#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "base/format.h"
#include "base/parse.h"
#include "brdf/angle_grid.h"
#include "studies/check.h"

namespace onlab {

namespace {

using json = nlohmann::ordered_json;

// A non-finite figure as null: JSON has no NaN (nlohmann writes null for it anyway).
json value(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json optional_value(const std::optional<double>& v) { return v ? value(*v) : json(nullptr); }

// printf's %g with its exponent as people write it: 1e20, 1e-7 (not 1e+20, 1e-07).
std::string plain_exponent(std::string s)
{
    const size_t e = s.find('e');
    if (e == std::string::npos)
        return s;
    size_t digits = e + 1 + (s[e + 1] == '+' || s[e + 1] == '-');
    std::string sign = s[e + 1] == '-' ? "-" : "";
    while (digits + 1 < s.size() && s[digits] == '0')
        ++digits;
    return s.substr(0, e + 1) + sign + s.substr(digits);
}

// An input of onlab's (an angle, sigma, rho) to 9 digits: 90 deg less 1e-7 rad is not 90.
std::string input(double v) { return plain_exponent(format_text("%.9g", v)); }

std::string verdict_text(const std::optional<CheckVerdict>& verdict)
{
    if (!verdict)
        return "none";
    return verdict->pass ? "pass" : "fail: " + verdict->reason;
}

std::string count_text(const ValueFaults& f)
{
    return "NaN " + std::to_string(f.nan) + ", Inf " + std::to_string(f.inf) + ", negative " +
           std::to_string(f.negative);
}

json point_json(const std::optional<CheckPoint>& p)
{
    if (!p)
        return nullptr;
    return {{"where", p->where},
            {"theta_i_deg", p->theta_i_deg},
            {"theta_r_deg", p->theta_r_deg},
            {"phi_deg", p->phi_deg},
            {"sigma", p->sigma},
            {"rho", p->rho},
            {"value", value(p->value)},
            {"value_text", exact_number(p->value)},
            {"reference", value(p->reference)},
            {"beyond_domain", p->beyond_domain}};
}

// The counts and where each kind is first (the most negative value for negative).
json faults_json(const ValueFaults& f)
{
    return {{"nan", f.nan},
            {"inf", f.inf},
            {"negative", f.negative},
            {"nan_at", point_json(f.nan_at)},
            {"inf_at", point_json(f.inf_at)},
            {"negative_at", point_json(f.negative_at)}};
}

void markdown_models(std::string& out, const CheckReport& r)
{
    out += "\n## 2. Error against every built-in model (off grazing: both theta <= 80 deg)\n\n"
           "| model | max | RMS | max with grazing | max in regions | after scale and "
           "sigma mapping: RMS | scale |\n|---|---|---|---|---|---|---|\n";
    for (const ModelError& e : r.against)
        out += "| " + e.model.name() + " | " + format_text("%.4g", e.max) + " | " +
               format_text("%.4g", e.rms) + " | " + format_text("%.4g", e.max_grazing) + " | " +
               format_text("%.4g", e.region_max) + " | " + format_text("%.4g", e.corrected_rms) +
               " | " + format_text("%.4g", e.scale) + " |\n";
    const ModelError& c = r.closest_model();
    out += "\nclosest: " + c.model.name() + " (least RMS after its best scale and sigma mapping)\n";
    out += "\nPer sigma against " + c.model.name() +
           ":\n\n| sigma | max | RMS | best sigma' |\n"
           "|---|---|---|---|\n";
    for (size_t s = 0; s < r.sigmas.size(); ++s)
        out += "| " + format_text("%.4g", r.sigmas[s]) + " | " +
               format_text("%.4g", c.sigma_max[s]) + " | " + format_text("%.4g", c.sigma_rms[s]) +
               " | " + format_text("%.4g", c.best_sigmas[s]) + " |\n";
}

void markdown_regions(std::string& out, const CheckReport& r)
{
    out += "\n## 6. Extreme regions (worst error against " + r.closest_model().model.name() +
           ")\n\n| region | probes | NaN | Inf | negative | worst away | worst grazing |\n"
           "|---|---|---|---|---|---|---|\n";
    for (const RegionCheck& g : r.regions)
        out += "| " + g.name + " | " + std::to_string(g.probes) + " | " +
               std::to_string(g.faults.nan) + " | " + std::to_string(g.faults.inf) + " | " +
               std::to_string(g.faults.negative) + " | " + format_text("%.4g", g.worst_away) +
               " | " + format_text("%.4g", g.worst_grazing) + " |\n";
    if (r.beyond_probes == 0)
        return;
    out += "\nBeyond onlab's domain (sigma > " + exact_number(kMaxSigma) +
           ", which render, eval and scene files refuse): probes the stability study keeps, "
           "reported apart and left out of the verdict unless --beyond-domain.\n\n"
           "| region | probes | NaN | Inf | negative | worst away | worst grazing |\n"
           "|---|---|---|---|---|---|---|\n";
    for (const RegionCheck& g : r.regions)
        if (g.beyond_probes)
            out += "| " + g.name + " | " + std::to_string(g.beyond_probes) + " | " +
                   std::to_string(g.beyond_faults.nan) + " | " +
                   std::to_string(g.beyond_faults.inf) + " | " +
                   std::to_string(g.beyond_faults.negative) + " | " +
                   format_text("%.4g", g.beyond_worst_away) + " | " +
                   format_text("%.4g", g.beyond_worst_grazing) + " |\n";
}

void markdown_albedo(std::string& out, const CheckReport& r)
{
    out += "\n## 7. White-furnace albedo (rho = 1), max over theta_i\n\n"
           "| sigma | max | at theta_i (deg) | quadrature bound | above 1 | above 1 at theta_i "
           "(deg) |\n|---|---|---|---|---|---|\n";
    for (const AlbedoCheck& a : r.albedo) {
        std::string where;
        for (double t : a.exceeds_at_deg) // at most the 9 theta_i of the furnace
            where += (where.empty() ? "" : ", ") + format_text("%.4g", t);
        out += "| " + format_text("%.4g", a.sigma) + " | " + format_text("%.4g", a.max) + " | " +
               format_text("%.4g", a.theta_i_deg) + " | " + format_text("%.4g", a.error) + " | " +
               (a.exceeds ? "yes" : "no") + " | " + (where.empty() ? "-" : where) + " |\n";
    }
}

// A region's counts and worst errors, within onlab's domain; those beyond it in "beyond_domain"
// (null where the region has no probe beyond it).
json region_json(const RegionCheck& g)
{
    json beyond = nullptr;
    if (g.beyond_probes)
        beyond = {{"probes", g.beyond_probes},
                  {"nan", g.beyond_faults.nan},
                  {"inf", g.beyond_faults.inf},
                  {"negative", g.beyond_faults.negative},
                  {"worst_away", value(g.beyond_worst_away)},
                  {"worst_grazing", value(g.beyond_worst_grazing)}};
    return {{"region", g.name},
            {"probes", g.probes},
            {"nan", g.faults.nan},
            {"inf", g.faults.inf},
            {"negative", g.faults.negative},
            {"worst_away", value(g.worst_away)},
            {"worst_grazing", value(g.worst_grazing)},
            {"beyond_domain", beyond}};
}

} // namespace

std::string exact_number(double v)
{
    if (std::isnan(v))
        return "NaN";
    if (std::isinf(v))
        return v < 0 ? "-Inf" : "Inf";
    std::string text;
    for (int digits = 1; digits <= 17; ++digits) { // 17 always reads back
        text = format_text("%.*g", digits, v);
        if (std::strtod(text.c_str(), nullptr) == v)
            break;
    }
    return plain_exponent(text);
}

std::string describe(const CheckPoint& p)
{
    return "theta_i = " + input(p.theta_i_deg) + " deg, theta_r = " + input(p.theta_r_deg) +
           " deg, phi = " + input(p.phi_deg) + " deg, sigma = " + input(p.sigma) +
           " rad, rho = " + input(p.rho) + ", in " + p.where +
           (p.beyond_domain ? ", beyond onlab's domain (sigma <= " + exact_number(kMaxSigma) + ")"
                            : "");
}

std::string check_markdown(const CheckReport& r, const std::optional<Model>& against,
                           const std::optional<CheckVerdict>& verdict)
{
    const ModelError& c = r.closest_model();
    std::string out = "# onlab check " + r.name + "\n\nFigures in pi Lr/(rho E0) over " +
                      std::to_string(r.grid_points) + " points of the dense grid" +
                      (r.renderer.empty() ? "" : ", evaluated by " + r.renderer) + ".\n\n";
    out += "- 1. at sigma = 0, max error against lambert: " +
           format_text("%.4g", r.sigma0_vs_lambert_max) + " off grazing, " +
           format_text("%.4g", r.sigma0_vs_lambert_max_grazing) + " with grazing\n";
    out += "- 2. closest model: " + c.model.name() + " (max " + format_text("%.4g", c.max) +
           ", RMS " + format_text("%.4g", c.rms) + " off grazing)\n";
    out += "- 3. best scale against " + c.model.name() + ": " + format_text("%.4g", c.scale) +
           " (1/pi = 0.3183, pi = 3.142)\n";
    out += "- 4. roughness mapping: sigma' = " + format_text("%.4g", r.law_c) + " sigma^" +
           format_text("%.4g", r.law_p) + " (over " + std::to_string(r.law_points) + " sigmas)\n";
    out += "- 5. reciprocity: max " + format_text("%.4g", r.reciprocity_max) +
           " (pi |f_r(l,v) - f_r(v,l)| / rho)\n";
    out += "- 6. " + count_text(r.faults) +
           " (grid, extreme regions and white furnace, sigma <= " + exact_number(kMaxSigma) +
           "); beyond that domain, " + count_text(r.beyond_faults) + " over " +
           std::to_string(r.beyond_probes) + " probes (reported apart)\n";
    out += "- 7. white-furnace albedo: max " + format_text("%.4g", r.albedo_max) + "\n";
    if (r.cost_ratio_to_lambert)
        out += "- 8. cost: " + format_text("%.4g", *r.cost_ratio_to_lambert) + "x lambert, " +
               format_text("%.4g", *r.cost_ratio_to_closest) + "x " + c.model.name() +
               " (whole-frame median times, the unlit floor included, bench frame); shading "
               "above the floor: " +
               (r.cost_shading_ratio_to_lambert
                    ? format_text("%.4g", *r.cost_shading_ratio_to_lambert) + "x lambert"
                    : std::string("not shown beyond the floor's noise")) +
               "\n";
    else if (!r.cost_note.empty())
        out += "- 8. cost: not measured (" + r.cost_note + ")\n";
    if (against)
        out += "- verdict against " + against->name() + ": " + verdict_text(verdict) + "\n";
    markdown_models(out, r);
    markdown_regions(out, r);
    markdown_albedo(out, r);
    return out;
}

std::string check_json(const CheckReport& r, const std::optional<Model>& against,
                       const std::optional<CheckVerdict>& verdict)
{
    json models = json::array(), mapping = json::array(), regions = json::array(),
         albedo = json::array();
    for (const ModelError& e : r.against) {
        json per_sigma = json::array();
        for (size_t s = 0; s < r.sigmas.size(); ++s)
            per_sigma.push_back({{"sigma", r.sigmas[s]},
                                 {"max", value(e.sigma_max[s])},
                                 {"rms", value(e.sigma_rms[s])},
                                 {"best_sigma", e.best_sigmas[s]}});
        models.push_back({{"model", e.model.name()},
                          {"max", value(e.max)},
                          {"rms", value(e.rms)},
                          {"max_grazing", value(e.max_grazing)},
                          {"corrected_rms", value(e.corrected_rms)},
                          {"corrected_max", value(e.corrected_max)},
                          {"scale", value(e.scale)},
                          {"region_max", value(e.region_max)},
                          {"beyond_domain_region_max", value(e.beyond_max)},
                          {"per_sigma", per_sigma}});
    }
    const ModelError& c = r.closest_model();
    for (size_t s = 0; s < r.sigmas.size(); ++s)
        mapping.push_back({{"sigma", r.sigmas[s]}, {"best_sigma", c.best_sigmas[s]}});
    for (const RegionCheck& g : r.regions)
        regions.push_back(region_json(g));
    for (const AlbedoCheck& a : r.albedo)
        albedo.push_back({{"sigma", a.sigma},
                          {"max", value(a.max)},
                          {"theta_i_deg", a.theta_i_deg},
                          {"error", value(a.error)},
                          {"exceeds_1", a.exceeds},
                          {"exceeds_1_at_theta_i_deg", a.exceeds_at_deg},
                          {"nan", a.faults.nan},
                          {"inf", a.faults.inf},
                          {"negative", a.faults.negative}});
    json out = {
        {"shader", r.name},
        {"renderer", r.renderer},
        {"units", "pi Lr/(rho E0)"},
        {"grazing_deg", kGrazingDeg},
        {"closest", c.model.name()},
        {"scale", value(c.scale)},
        {"sigma0_vs_lambert_max", value(r.sigma0_vs_lambert_max)},
        {"sigma0_vs_lambert_max_grazing", value(r.sigma0_vs_lambert_max_grazing)},
        {"against", models},
        {"mapping", mapping},
        {"mapping_law", {{"c", value(r.law_c)}, {"p", value(r.law_p)}, {"points", r.law_points}}},
        {"reciprocity_max", value(r.reciprocity_max)},
        {"domain", {{"sigma_min", 0}, {"sigma_max", kMaxSigma}}},
        {"nonfinite", r.faults.nan + r.faults.inf},
        {"nan", r.faults.nan},
        {"inf", r.faults.inf},
        {"negative", r.faults.negative},
        {"faults", faults_json(r.faults)},
        {"beyond_domain", {{"probes", r.beyond_probes}, {"faults", faults_json(r.beyond_faults)}}},
        {"regions", regions},
        {"albedo", albedo},
        {"albedo_max", value(r.albedo_max)},
        {"cost_ratio_to_lambert", optional_value(r.cost_ratio_to_lambert)},
        {"cost_ratio_to_closest", optional_value(r.cost_ratio_to_closest)},
        {"cost_shading_ratio_to_lambert", optional_value(r.cost_shading_ratio_to_lambert)},
        {"cost_note", r.cost_note.empty() ? json(nullptr) : json(r.cost_note)},
        {"against_model", against ? json(against->name()) : json(nullptr)},
        {"tolerance", verdict ? json(verdict->tolerance) : json(nullptr)},
        {"beyond_domain_counted", verdict ? json(verdict->beyond_domain) : json(nullptr)},
        {"verdict", verdict ? json(verdict->pass ? "pass" : "fail") : json(nullptr)},
        {"verdict_reason", verdict && !verdict->pass ? json(verdict->reason) : json(nullptr)},
        {"verdict_failure", verdict && !verdict->pass
                                ? json{{"kind", verdict->kind},
                                       {"largest_error", value(verdict->error)},
                                       {"at", point_json(verdict->at)}}
                                : json(nullptr)}};
    return out.dump(2) + "\n";
}

} // namespace onlab
