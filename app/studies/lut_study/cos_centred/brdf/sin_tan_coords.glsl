// The LUT study's layout cos_centred (lut/sin_tan_lut.h): the table indexed by cos on [0, 1],
// both ends on texel centres. In place of glsl/brdf/sin_tan_coords.glsl (a ShaderLibrary overlay).
vec2 on_sin_tan_coords(vec2 cos_r_i, float size) { return (cos_r_i * (size - 1.0) + 0.5) / size; }
