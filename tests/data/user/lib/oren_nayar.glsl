// A verbatim copy of onlab's glsl/brdf/oren_nayar.glsl as a user's library, but for this header
// and the lookup-table functions, left out (a user shader takes no sampler). Why a copy: the tests
// that load onlab's own code as a user file and expect the built-in's values (within 1e-6) test
// the user path (the loader, the isolation, the program per model), not the maths, which the
// built-ins' own tests against the double C++ reference cover. Keep it in step with the original.
// Every function returns Lr/E0, unclamped.

const float PI = 3.14159265358979323846;

// sqrt of a quantity that is >= 0 in exact arithmetic but can round below it.
float safe_sqrt(float x) { return sqrt(max(x, 0.0)); }

// sigma^2 / (sigma^2 + k): sigma^2 overflows float past 1.8e19, and inf/inf is NaN.
float sigma2_ratio(float sigma, float k)
{
    float s2 = min(sigma * sigma, 1e30);
    return s2 / (s2 + k);
}

// The sigma-dependent constants: sigma^2 / (sigma^2 + k) for the paper's four k, and Fujii's r
// with its A (glsl/brdf/eon.glsl): computed once per material on the CPU for the sphere shader
// (a uniform), per fragment in eval.
struct Roughness {
    float r09, r13, r33, r57;
    float fon_r, fon_a;
};

// Fujii's r from the 1994 sigma: B/A of eq. 47 (docs/roughness.md).
float fon_r_from_sigma(float r09, float r33) { return min(0.45 * r09 / (1.0 - 0.5 * r33), 1.0); }

// Fujii 2013 / Portsmouth et al. 2025: A = 1 / (1 + (1/2 - 2/(3 pi)) r), the pi taken out.
const float FON_C1 = 0.5 - 2.0 / (3.0 * PI);
float fon_a(float fon_r) { return 1.0 / (1.0 + FON_C1 * fon_r); }

Roughness on_roughness(float sigma)
{
    Roughness r;
    r.r09 = sigma2_ratio(sigma, 0.09);
    r.r13 = sigma2_ratio(sigma, 0.13);
    r.r33 = sigma2_ratio(sigma, 0.33);
    r.r57 = sigma2_ratio(sigma, 0.57);
    r.fon_r = fon_r_from_sigma(r.r09, r.r33);
    r.fon_a = fon_a(r.fon_r);
    return r;
}

// The angles of the 1994 paper, from vectors (see app/brdf/oren_nayar.h).
struct Geometry {
    float cos_i, sin_i;
    float cos_r, sin_r;
    float s;       // L.V - (N.L)(N.V) = sin(theta_i) sin(theta_r) cos(phi)
    float cos_phi; // 0 where a projection vanishes (beta = 0 there)
};

Geometry on_geometry(vec3 n, vec3 l, vec3 v)
{
    float n_l = dot(n, l);
    float n_v = dot(n, v);
    vec3 lp = l - n * n_l;
    vec3 vp = v - n * n_v;
    Geometry g;
    g.cos_i = clamp(n_l, 0.0, 1.0);
    g.cos_r = clamp(n_v, 0.0, 1.0);
    float ll = dot(lp, lp);
    float vv = dot(vp, vp);
    g.sin_i = min(sqrt(ll), 1.0);
    g.sin_r = min(sqrt(vv), 1.0);
    g.s = dot(lp, vp);
    // The floor keeps the quotient finite where a projection is (nearly) zero.
    g.cos_phi = clamp(g.s / sqrt(max(ll * vv, 1e-30)), -1.0, 1.0);
    return g;
}

// Lambert 1760: rho/pi * cos(theta_i).
vec3 lambert(vec3 n, vec3 l, vec3 rho)
{
    return rho / PI * clamp(dot(n, l), 0.0, 1.0);
}

// Oren & Nayar 1994, eq. 30 (L1) and eq. 39 (L2); cos(theta_i) folded into the tangents.
void on_full_terms(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho, out vec3 l1, out vec3 l2)
{
    Geometry g = on_geometry(n, l, v);
    if (!(g.cos_i > 0.0)) {
        l1 = l2 = vec3(0.0);
        return;
    }
    float theta_i = atan(g.sin_i, g.cos_i);
    float theta_r = atan(g.sin_r, g.cos_r);
    bool light_is_alpha = theta_i >= theta_r;
    float alpha = light_is_alpha ? theta_i : theta_r;
    float beta = light_is_alpha ? theta_r : theta_i;
    float sin_a = light_is_alpha ? g.sin_i : g.sin_r;
    float cos_a = light_is_alpha ? g.cos_i : g.cos_r;
    float sin_b = light_is_alpha ? g.sin_r : g.sin_i;
    float cos_b = light_is_alpha ? g.cos_r : g.cos_i; // >= cos_i > 0

    float r09 = r.r09;
    float c1 = 1.0 - 0.5 * r.r33;
    float two_b_pi = 2.0 * beta / PI;
    float c2 = g.cos_phi >= 0.0 ? 0.45 * r09 * sin_a
                                : 0.45 * r09 * (sin_a - two_b_pi * two_b_pi * two_b_pi);
    float four_ab = 4.0 * alpha * beta / (PI * PI);
    float c3 = 0.125 * r09 * four_ab * four_ab;
    float cos_i_tan_b = g.cos_i * sin_b / cos_b;
    // tan((a+b)/2) = (sin a + sin b) / (cos a + cos b)
    float cos_i_tan_half = g.cos_i * (sin_a + sin_b) / (cos_a + cos_b);

    l1 = rho / PI *
         (g.cos_i * c1 + g.cos_phi * c2 * cos_i_tan_b +
          (1.0 - abs(g.cos_phi)) * c3 * cos_i_tan_half);
    l2 = 0.17 * rho * rho / PI * g.cos_i * r.r13 *
         (1.0 - g.cos_phi * two_b_pi * two_b_pi);
}

vec3 on_full(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho)
{
    vec3 l1, l2;
    on_full_terms(n, l, v, r, rho, l1, l2);
    return l1 + l2;
}

vec3 on_full_l1(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho)
{
    vec3 l1, l2;
    on_full_terms(n, l, v, r, rho, l1, l2);
    return l1;
}

// Oren & Nayar 1994, eq. 47 (A with 0.33, or the footnote's 0.57), without trigonometry:
// max(0, cos phi) sin(alpha) tan(beta) = max(0, s) / max(cos_i, cos_r).
vec3 on_simple(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho, bool footnote)
{
    Geometry g = on_geometry(n, l, v);
    if (!(g.cos_i > 0.0))
        return vec3(0.0);
    float a = 1.0 - 0.5 * (footnote ? r.r57 : r.r33);
    float b = 0.45 * r.r09;
    float cos_b = max(g.cos_i, g.cos_r);
    return rho / PI * (g.cos_i * a + b * max(g.s, 0.0) * (g.cos_i / cos_b));
}
