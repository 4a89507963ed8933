#version 330 core
// Shows the renderer's linear image in an 8-bit window: sRGB-encoded here, with the same curve
// as OpenImageIO's linear -> sRGB, so that a window screenshot matches `onlab render`'s PNG.
uniform sampler2D u_image;
out vec4 o_color;

vec3 srgb_encode(vec3 c)
{
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

void main()
{
    o_color = vec4(srgb_encode(texelFetch(u_image, ivec2(gl_FragCoord.xy), 0).rgb), 1.0);
}
