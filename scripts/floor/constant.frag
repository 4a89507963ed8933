#version 330 core
// The unlit floor's first step (scripts/lab/floor.py): sphere.frag replaced by a constant colour
// over every fragment of the impostors, so that a frame costs the rasterization and the write.
// Self-contained: it reads none of glsl/ and no input, so any impostor.vert links to it.
layout(location = 0) out vec4 onlab_o_color;
layout(location = 1) out vec4 onlab_o_inputs;

void main()
{
    onlab_o_color = vec4(0.5, 0.5, 0.5, 1.0);
    onlab_o_inputs = vec4(0.0);
}
