#version 330 core
// The light source's cube is drawn unlit, in the light's colour (the object block's material).
#include "lighting.glsl"
#include "blocks.glsl"

out vec4 FragColor;

void main() {
    FragColor = vec4(object.material.color, 1.0);
}
