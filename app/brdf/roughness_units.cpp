// r in [0, 1] against sigma in radians (docs/roughness.md).
#include "brdf/roughness_units.h"

#include "base/errors.h"
#include "base/format.h"
#include "base/parse.h"
#include "brdf/oren_nayar.h"

namespace onlab {

double fon_r_of_sigma(double sigma) { return brdf::on_roughness(sigma).fon_r; }

double max_mapped_r() { return fon_r_of_sigma(kMaxSigma); }

const char* unmapped_r_why()
{
    return "is not below 0.9: r(sigma) of docs/roughness.md tends to 0.9 as sigma grows, and no "
           "sigma reaches it";
}

double sigma_of_fon_r(double r)
{
    if (!(r >= 0 && r <= max_mapped_r())) {
        throw UsageError(format_text("'%.6g': a roughness r within [0, %.6g] expected (r(sigma) of "
                                     "docs/roughness.md tends to 0.9 as sigma grows)",
                                     r, max_mapped_r()));
    }
    // r(sigma) rises monotonically from 0 (docs/roughness.md's table): bisect until the interval
    // stops shrinking, which in double is about 60 steps from [0, kMaxSigma].
    double lo = 0, hi = kMaxSigma;
    for (int k = 0; k < 2000 && lo < hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
            break;
        (fon_r_of_sigma(mid) < r ? lo : hi) = mid;
    }
    return r - fon_r_of_sigma(lo) <= fon_r_of_sigma(hi) - r ? lo : hi;
}

std::vector<double> parse_roughness(const std::string& option, const std::string& text)
{
    std::vector<double> sigmas;
    for (double r : parse_bounded_list(option, text, "r", max_mapped_r(), unmapped_r_why()))
        sigmas.push_back(sigma_of_fon_r(r));
    return sigmas;
}

const char* roughness_unit_header(RoughnessUnit unit)
{
    return unit == RoughnessUnit::r ? "r (0..1)" : "sigma (rad)";
}

double in_unit(double sigma, RoughnessUnit unit)
{
    return unit == RoughnessUnit::r ? fon_r_of_sigma(sigma) : sigma;
}

} // namespace onlab
