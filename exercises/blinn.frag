#version 330 core
// Blinn-Phong: the specular term from the half vector between the light's and the viewer's
// directions, instead of the reflected light. The ambient term is done.
out vec4 FragColor;

in vec3 Normal;
in vec3 FragPos;

uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;

void main()
{
    float ambientStrength = 0.1;
    vec3 ambient = ambientStrength * lightColor;

    // TODO: the diffuse term.
    vec3 diffuse = vec3(0.0);

    // TODO: the specular term: the unit half vector of the directions to the light and to the
    // viewer, its dot product with the normal (not below zero) to the power 32, times 0.5 and
    // the light's colour.
    float specularStrength = 0.5;
    vec3 specular = vec3(0.0);

    vec3 result = (ambient + diffuse + specular) * objectColor;
    FragColor = vec4(result, 1.0);
}
