// A heat map for the difference view, black -> purple -> red -> yellow -> white over t in [0, 1]
// (linear RGB). Mirrored in app/render/heat.h (heat()) for the colour bars.
vec3 onlab_heat(float t)
{
    t = clamp(t, 0.0, 1.0);
    const vec3 c0 = vec3(0.0, 0.0, 0.0);
    const vec3 c1 = vec3(0.12, 0.0, 0.25);
    const vec3 c2 = vec3(0.75, 0.02, 0.05);
    const vec3 c3 = vec3(1.0, 0.6, 0.0);
    const vec3 c4 = vec3(1.0, 1.0, 1.0);
    if (t < 0.25)
        return mix(c0, c1, t / 0.25);
    if (t < 0.5)
        return mix(c1, c2, (t - 0.25) / 0.25);
    if (t < 0.75)
        return mix(c2, c3, (t - 0.5) / 0.25);
    return mix(c3, c4, (t - 0.75) / 0.25);
}
