#version 330 core
// The unlit floor's second step (scripts/lab/floor.py): the constant colour, and the impostor's
// analytic coverage written as alpha. It reads only impostor.vert's centre and radius.
flat in vec3 onlab_v_center_radius_px; // from the bottom-left corner, in pixels
layout(location = 0) out vec4 onlab_o_color;
layout(location = 1) out vec4 onlab_o_inputs;

// The fraction of the pixel inside the circle, as sphere.frag takes it: the silhouette straight
// across the pixel at the distance of its centre.
float coverage_at(float dist, float r) { return clamp(r - dist + 0.5, 0.0, 1.0); }

void main()
{
    vec2 d = gl_FragCoord.xy - onlab_v_center_radius_px.xy;
    onlab_o_color = vec4(0.5, 0.5, 0.5, coverage_at(length(d), onlab_v_center_radius_px.z));
    onlab_o_inputs = vec4(0.0);
}
