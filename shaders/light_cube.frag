#version 330 core
// The light source's cube is drawn unlit, in the light's colour.
uniform vec3 lightColor;

out vec4 FragColor;

void main() {
    FragColor = vec4(lightColor, 1.0);
}
