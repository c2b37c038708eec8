#version 330 core
// Ambient and diffuse lighting. The ambient term is done; write the diffuse term.
out vec4 FragColor;

in vec3 Normal;
in vec3 FragPos;

uniform vec3 lightPos;
uniform vec3 lightColor;
uniform vec3 objectColor;

void main()
{
    float ambientStrength = 0.1;
    vec3 ambient = ambientStrength * lightColor;

    // TODO: the diffuse term. The unit normal, the unit direction from the fragment to the
    // light, their dot product kept from going below zero, times the light's colour.
    vec3 diffuse = vec3(0.0);

    vec3 result = (ambient + diffuse) * objectColor;
    FragColor = vec4(result, 1.0);
}
