#version 330 core
// A unit sphere placed on screen in pixels under an orthographic camera looking down -z.
layout(location = 0) in vec3 a_position; // on the unit sphere: also the normal

uniform vec2 u_viewport_px;
uniform vec2 u_center_px; // from the bottom-left corner
uniform float u_radius_px;

out vec3 v_normal;

void main()
{
    v_normal = a_position;
    vec2 px = u_center_px + a_position.xy * u_radius_px;
    gl_Position = vec4(px / u_viewport_px * 2.0 - 1.0, -a_position.z * 0.5, 1.0);
}
