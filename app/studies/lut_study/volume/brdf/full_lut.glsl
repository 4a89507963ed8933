// The LUT study's 3D form of the full model: the chapter's proposal, one table over
// (u_r, u_i, cos phi) (lut/full_lut.h, make_volume_lut), its cosines indexed as onlab's 2D
// table's, cos phi linearly, both ends on texel centres. In place of glsl/brdf/full_lut.glsl (a
// ShaderLibrary overlay); `full_lut` is unused.
uniform sampler3D u_full_lut_3d;

void on_full_lut_terms(vec3 n, vec3 l, vec3 v, Roughness r, vec3 rho, sampler2D full_lut,
                       out vec3 l1, out vec3 l2)
{
    Geometry g = on_geometry(n, l, v);
    if (!(g.cos_i > 0.0)) {
        l1 = l2 = vec3(0.0);
        return;
    }
    vec2 u = sqrt(1.0 - vec2(g.cos_r, g.cos_i)); // cos is clamped to [0, 1]
    // r: L1's angle part without sigma^2/(sigma^2 + 0.09); g: L2's without cos_i.
    float size = float(textureSize(u_full_lut_3d, 0).x);
    vec3 tc = (vec3(u, 0.5 * (g.cos_phi + 1.0)) * (size - 1.0) + 0.5) / size;
    vec2 t = texture(u_full_lut_3d, tc).rg;
    l1 = rho * ((1.0 / PI) * (g.cos_i * (1.0 - 0.5 * r.r33) + r.r09 * t.r));
    l2 = rho * rho * ((0.17 / PI) * g.cos_i * r.r13 * t.g);
}
