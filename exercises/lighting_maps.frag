#version 330 core
// The Lighting maps chapter: the material's colours are maps now. phonglab binds the diffuse map
// (the crate: wood and steel) to material.diffuse and the specular map (the steel bright, the
// wood almost black) to material.specular, and sets the light's terms. The ambient term is
// done; write the diffuse and the specular terms, each with its map's texel at TexCoords.
out vec4 FragColor;

struct Material {
    sampler2D diffuse;
    sampler2D specular;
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
in vec2 TexCoords;

uniform vec3 viewPos;
uniform Material material;
uniform Light light;

void main()
{
    vec3 ambient = light.ambient * texture(material.diffuse, TexCoords).rgb;

    // TODO: the diffuse term: light.diffuse times max(N.L, 0) times the diffuse map's texel.
    vec3 diffuse = vec3(0.0);

    // TODO: the specular term: light.specular times spec times the specular map's texel, spec
    // the reflected light's dot product with the direction to the viewer (not below zero) to
    // the power material.shininess.
    vec3 specular = vec3(0.0);

    vec3 result = ambient + diffuse + specular;
    FragColor = vec4(result, 1.0);
}
