// The full model with every angle-dependent factor from onlab's one RGBA table (lut/full_lut.h):
// r, g = cos(beta) tan(beta) times C2's two branches, b = cos_i tan((alpha+beta)/2) times C3's
// angle factor, a = (2 beta/pi)^2; cos phi and the sigma factors are arithmetic, no trigonometry.
// Indexed as on_simple_lut, by u = sqrt(1 - cos). Needs oren_nayar.glsl (Geometry, Roughness).
void on_full_lut_terms(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho, sampler2D full_lut,
                       out vec3 l1, out vec3 l2)
{
    Geometry g = on_geometry(n, l, v);
    if (!(g.cos_i > 0.0)) {
        l1 = l2 = vec3(0.0);
        return;
    }
    vec2 u = sqrt(1.0 - vec2(g.cos_r, g.cos_i)); // cos is clamped to [0, 1]
    float size = float(textureSize(full_lut, 0).x);
    vec4 t = texture(full_lut, (u * (size - 1.0) + 0.5) / size);
    // The C2 factors hold cos(beta) tan(beta): cos_i / cos(beta) <= 1 makes it cos_i tan(beta).
    float c2 = (g.cos_phi >= 0.0 ? t.r : t.g) * (g.cos_i / max(g.cos_i, g.cos_r));
    l1 = rho * ((1.0 / PI) * (g.cos_i * (1.0 - 0.5 * r.r33) + 0.45 * r.r09 * g.cos_phi * c2 +
                              0.125 * r.r09 * (1.0 - abs(g.cos_phi)) * t.b));
    l2 = rho * rho * ((0.17 / PI) * g.cos_i * r.r13 * (1.0 - g.cos_phi * t.a));
}
