#version 330 core
// Phong lighting: ambient, diffuse and specular, in world space. The ambient term is done;
// write the diffuse and the specular terms.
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

    // TODO: the diffuse term (the unit normal against the unit direction to the light).
    vec3 diffuse = vec3(0.0);

    // TODO: the specular term. The direction to the viewer, the light's direction reflected
    // about the normal, their dot product (not below zero) to the power 32, times a strength
    // of 0.5 and the light's colour.
    float specularStrength = 0.5;
    vec3 specular = vec3(0.0);

    vec3 result = (ambient + diffuse + specular) * objectColor;
    FragColor = vec4(result, 1.0);
}
