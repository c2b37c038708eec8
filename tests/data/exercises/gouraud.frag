#version 330 core
// Exercise 4: Gouraud. The colour from the vertices, times the object's.
out vec4 FragColor;

in vec3 LightingColor;

uniform vec3 objectColor;

void main()
{
    FragColor = vec4(LightingColor * objectColor, 1.0);
}
