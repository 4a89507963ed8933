// The shading models in GLSL, function for function with app/brdf/oren_nayar.h (same names,
// same argument order; rho is a colour here, a scalar there). Every function returns
// Lr/E0 = f_r * cos(theta_i) in 1/sr, unclamped; onlab_brdf() in dispatch.glsl clamps at 0.
// A division by a constant is written as a multiplication by its reciprocal, which the compiler
// folds: llvmpipe runs x / PI as a division, one for each channel of a vec3 (docs/tradeoff.md,
// where the shading time goes). The colour multiplies last, after the scalar factors.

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

// theta in [0, pi/2] from sin(theta), cos(theta) >= 0 (unit up to rounding): atan2 to 2.5e-7 rad
// in float (tests/render/test_eval_gl.cpp). The GL's atan(y, x), with its two reciprocals and
// range fixes, cost llvmpipe more and was less exact (docs/tradeoff.md); app/brdf/oren_nayar.h's
// on_angle is std::atan2. The smaller of the two folds theta into [0, pi/4], whose half-angle
// tangent t = lo / (1 + hi) is at most tan(pi/8); 2 atan(t) is there an odd polynomial of degree
// 9 (scripts/angle_fit.py: near minimax, 7e-9 rad in exact arithmetic), in Estrin's order.
float on_angle(float sin_t, float cos_t)
{
    float t = min(sin_t, cos_t) / (1.0 + max(sin_t, cos_t));
    float u = t * t;
    float u2 = u * u;
    float p = (0.999999906 - 0.333322041 * u) +
              u2 * ((0.199619662 - 0.137548151 * u) + u2 * 0.0773456403);
    float a = 2.0 * t * p;
    return sin_t <= cos_t ? a : 0.5 * PI - a;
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
    // |n x l| = |lp| for a unit n, and it does not wait for n.l: every later step waits for the
    // sines (docs/tradeoff.md, where the shading time goes).
    vec3 n_x_l = cross(n, l);
    vec3 n_x_v = cross(n, v);
    float ll = dot(n_x_l, n_x_l);
    float vv = dot(n_x_v, n_x_v);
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
    return rho * ((1.0 / PI) * clamp(dot(n, l), 0.0, 1.0));
}

// Oren & Nayar 1994, eq. 30 (L1) and eq. 39 (L2); cos(theta_i) folded into the tangents.
void on_full_terms(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho, out vec3 l1, out vec3 l2)
{
    Geometry g = on_geometry(n, l, v);
    if (!(g.cos_i > 0.0)) {
        l1 = l2 = vec3(0.0);
        return;
    }
    // alpha = max(theta_i, theta_r) is the angle of the smaller cosine: chosen before the angles
    // are computed, each angle from its own sine and cosine.
    bool light_is_alpha = g.cos_i <= g.cos_r;
    float sin_a = light_is_alpha ? g.sin_i : g.sin_r;
    float cos_a = light_is_alpha ? g.cos_i : g.cos_r;
    float sin_b = light_is_alpha ? g.sin_r : g.sin_i;
    float cos_b = light_is_alpha ? g.cos_r : g.cos_i; // >= cos_i > 0
    float alpha = on_angle(sin_a, cos_a);
    float beta = on_angle(sin_b, cos_b);

    float r09 = r.r09;
    float c1 = 1.0 - 0.5 * r.r33;
    float two_b_pi = (2.0 / PI) * beta;
    float c2 = g.cos_phi >= 0.0 ? 0.45 * r09 * sin_a
                                : 0.45 * r09 * (sin_a - two_b_pi * two_b_pi * two_b_pi);
    float four_ab = (4.0 / (PI * PI)) * alpha * beta;
    float c3 = 0.125 * r09 * four_ab * four_ab;
    float cos_i_tan_b = g.cos_i * sin_b / cos_b;
    // tan((a+b)/2) = (sin a + sin b) / (cos a + cos b)
    float cos_i_tan_half = g.cos_i * (sin_a + sin_b) / (cos_a + cos_b);

    l1 = rho * ((1.0 / PI) * (g.cos_i * c1 + g.cos_phi * c2 * cos_i_tan_b +
                              (1.0 - abs(g.cos_phi)) * c3 * cos_i_tan_half));
    l2 = rho * rho * ((0.17 / PI) * g.cos_i * r.r13 * (1.0 - g.cos_phi * two_b_pi * two_b_pi));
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

// The full model through onlab's RGBA table, on_full_lut_terms, in a file of its own: the LUT
// study puts its 3D table's form in its place (app/studies/lut_study/).
#include "full_lut.glsl"

// Oren & Nayar 1994, eq. 47 (A with 0.33, or the footnote's 0.57), without trigonometry:
// max(0, cos phi) sin(alpha) tan(beta) = max(0, s) / max(cos_i, cos_r), with s = L.V - (N.L)(N.V)
// (the projections' product for a unit N, in two operations). The unlit case is selected before
// the colour multiplies, without a branch; the 0/0 where cos_i = cos_r = 0 is never selected.
vec3 on_simple(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho, bool footnote)
{
    float n_l = dot(n, l);
    float n_v = dot(n, v);
    float cos_i = clamp(n_l, 0.0, 1.0);
    float cos_r = clamp(n_v, 0.0, 1.0);
    float s = dot(l, v) - n_l * n_v;
    float a = 1.0 - 0.5 * (footnote ? r.r57 : r.r33);
    float b = 0.45 * r.r09;
    float cos_b = max(cos_i, cos_r);
    float k = cos_i > 0.0 ? cos_i * a + b * max(s, 0.0) * (cos_i / cos_b) : 0.0;
    // Keep this form: others (rho * ((1.0 / PI) * k) among them) shaded several times slower in
    // some processes on llvmpipe, the same machine code slow or not by where it landed.
    return rho * (k * (1.0 / PI));
}

// Where onlab's table holds (cos_r, cos_i), in a file of its own: the LUT study puts its other
// layouts in its place (app/studies/lut_study/).
#include "sin_tan_coords.glsl"

// The same model with sin(alpha) tan(beta) read from onlab's table (lut/sin_tan_lut.h), at
// on_sin_tan_coords.
vec3 on_simple_lut(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho, bool footnote,
                   sampler2D sin_tan_lut)
{
    Geometry g = on_geometry(n, l, v);
    if (!(g.cos_i > 0.0))
        return vec3(0.0);
    float a = 1.0 - 0.5 * (footnote ? r.r57 : r.r33);
    float b = 0.45 * r.r09;
    float size = float(textureSize(sin_tan_lut, 0).x);
    float c = texture(sin_tan_lut, on_sin_tan_coords(vec2(g.cos_r, g.cos_i), size)).r;
    return rho * ((1.0 / PI) * g.cos_i * (a + b * max(g.cos_phi, 0.0) * c));
}
