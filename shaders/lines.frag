#version 330 core
// Overlay lines are drawn unlit in their own colour.
#include "blocks.glsl"

in vec3 lineColor;
out vec4 FragColor;

void main() {
    FragColor = vec4(lineColor, 1.0);
}
