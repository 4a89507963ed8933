#version 330 core
// The unlit floor's step before any fragment (scripts/lab/floor.py): impostor.vert replaced by
// points off the screen, so that a frame costs the clear, the draw calls and glFinish alone.
void main()
{
    gl_PointSize = 1.0;
    gl_Position = vec4(4.0, 4.0, 0.0, 1.0); // outside the clip volume: nothing is rasterized
}
