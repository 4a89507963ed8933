#version 330 core
// Lambert times a parameter: the renderer's tests of --param and the window's slider. At
// gain = g it is g times onlab's lambert, pixel for pixel, to float rounding.
uniform float gain; // @param(0, 2, 1)

vec3 user_brdf(vec3 n, vec3 l, vec3 v, float sigma, vec3 rho)
{
    return gain * rho * max(dot(n, l), 0.0) / 3.14159265358979323846;
}
