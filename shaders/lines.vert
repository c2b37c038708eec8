#version 330 core
// Overlay lines (the light's path, the arrows at an inspected point), in world space.
#include "blocks.glsl"

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aColor;

out vec3 lineColor;

void main() {
    lineColor = aColor;
    gl_Position = frame.projection * frame.view * vec4(aPos, 1.0);
}
