#version 330 core
// Light casters, a directional light (the sun): phonglab sets light.direction, the direction
// the light shines in, the same at every fragment, (-0.2, -1, -0.3) as the chapter's, and the
// crate's maps and the light's terms as in Lighting maps. The light has no position: write the
// direction to the light from light.direction, then the diffuse and specular terms.
out vec4 FragColor;

struct Material {
    sampler2D diffuse;
    sampler2D specular;
    float shininess;
};

struct Light {
    vec3 direction;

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

    vec3 norm = normalize(Normal);
    // TODO: the direction to the light: light.direction points from the light, so negate it
    // (and normalize it).
    vec3 lightDir = vec3(0.0);

    // TODO: the diffuse term: light.diffuse times max(N.L, 0) times the diffuse map's texel.
    vec3 diffuse = vec3(0.0);

    // TODO: the specular term: light.specular times spec times the specular map's texel, spec
    // the reflected light's dot product with the direction to the viewer (not below zero) to
    // the power material.shininess.
    vec3 specular = vec3(0.0);

    vec3 result = ambient + diffuse + specular;
    FragColor = vec4(result, 1.0);
}
