#version 330 core
// Exercise 4: the colour lit at the vertices, interpolated. Nothing to change here.
out vec4 FragColor;

in vec3 LightingColor;

uniform vec3 objectColor;

void main()
{
    FragColor = vec4(LightingColor * objectColor, 1.0);
}
