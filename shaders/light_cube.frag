#version 330 core
// The light source's cube is drawn unlit, in the light's colour.
flat in vec3 cubeColor;

out vec4 FragColor;

void main() {
    FragColor = vec4(cubeColor, 1.0);
}
