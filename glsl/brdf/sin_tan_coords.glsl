// Where onlab's sin*tan table (lut/sin_tan_lut.h) holds (cos_r, cos_i): indexed by
// u = sqrt(1 - cos), texel k holding u = k / (size - 1), so both ends sit on texel centres and the
// singular corner is finite there. cos is clamped to [0, 1].
vec2 on_sin_tan_coords(vec2 cos_r_i, float size)
{
    vec2 u = sqrt(1.0 - cos_r_i);
    return (u * (size - 1.0) + 0.5) / size;
}
