#version 330 core
// The light source's cube: positions only, read from the lit object's VBO with stride 6.
#include "lighting.glsl"
#include "blocks.glsl"

layout(location = 0) in vec3 aPos;

void main() {
    gl_Position = frame.projection * frame.view * object.model * vec4(aPos, 1.0);
}
