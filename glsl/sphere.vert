#version 330 core
// A unit sphere placed on screen in pixels under an orthographic camera looking down -z.
// On the unit sphere: also the normal.
layout(location = 0) in vec3 onlab_a_position;

uniform vec2 onlab_viewport_px;
uniform vec2 onlab_center_px; // from the bottom-left corner
uniform float onlab_radius_px;

out vec3 onlab_v_normal;

void main()
{
    onlab_v_normal = onlab_a_position;
    vec2 px = onlab_center_px + onlab_a_position.xy * onlab_radius_px;
    gl_Position = vec4(px / onlab_viewport_px * 2.0 - 1.0, -onlab_a_position.z * 0.5, 1.0);
}
