#version 330 core
// Overlay lines (the light's path, the arrows at an inspected point), in world space.
#include "blocks.glsl"

layout(location = LOCATION_POSITION) in vec3 aPos;  // src/render/vertex_layout.h
layout(location = LOCATION_LINE_COLOR) in vec3 aColor;

out vec3 lineColor;

void main() {
    lineColor = aColor;
    gl_Position = frame.projection * frame.view * vec4(aPos, 1.0);
}
