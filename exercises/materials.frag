#version 330 core
// The Materials chapter: each term's colour from the material and the light, set by phonglab
// through the chapter's structs (the table's material with --material NAME; its shininess is
// the table's times 128). The ambient term is done; write the diffuse and the specular terms.
out vec4 FragColor;

struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
};

struct Light {
    vec3 position;

    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

in vec3 FragPos;
in vec3 Normal;

uniform vec3 viewPos;
uniform Material material;
uniform Light light;

void main()
{
    vec3 ambient = light.ambient * material.ambient;

    // TODO: the diffuse term: light.diffuse times (max(N.L, 0) times material.diffuse).
    vec3 diffuse = vec3(0.0);

    // TODO: the specular term: light.specular times (spec times material.specular), spec the
    // reflected light's dot product with the direction to the viewer (not below zero) to the
    // power material.shininess.
    vec3 specular = vec3(0.0);

    vec3 result = ambient + diffuse + specular;
    FragColor = vec4(result, 1.0);
}
