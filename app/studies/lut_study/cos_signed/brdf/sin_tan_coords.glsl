// The LUT study's chapter layouts (chapter_offset, chapter_centred: lut/sin_tan_lut.h): the table
// indexed by cos on [-1, 1], as the chapter samples it. In place of glsl/brdf/sin_tan_coords.glsl
// (a ShaderLibrary overlay).
vec2 on_sin_tan_coords(vec2 cos_r_i, float size) { return (cos_r_i + 1.0) / 2.0; }
