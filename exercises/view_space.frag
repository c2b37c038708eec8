#version 330 core
// Exercise 3: Phong in view space, where the viewer is at the origin. The ambient term is done.
out vec4 FragColor;

in vec3 FragPos;
in vec3 Normal;
in vec3 LightPos;  // the light, in view space

uniform vec3 lightColor;
uniform vec3 objectColor;

void main()
{
    float ambientStrength = 0.1;
    vec3 ambient = ambientStrength * lightColor;

    // TODO: the diffuse term, with LightPos.
    vec3 diffuse = vec3(0.0);

    // TODO: the specular term (strength 0.5, power 32); in view space the viewer is at
    // (0, 0, 0), so the direction to it is -FragPos.
    float specularStrength = 0.5;
    vec3 specular = vec3(0.0);

    vec3 result = (ambient + diffuse + specular) * objectColor;
    FragColor = vec4(result, 1.0);
}
