#version 330 core
// The Lighting maps chapter's exercise 1: invert the specular map, so that the wood shines and
// the steel does not. phonglab binds the crate's maps as in the lighting-maps exercise; the
// terms are done.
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

    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(light.position - FragPos);
    float diff = max(dot(norm, lightDir), 0.0);
    vec3 diffuse = light.diffuse * diff * texture(material.diffuse, TexCoords).rgb;

    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    // TODO: the specular map's texel inverted (1.0 minus it, in each channel).
    vec3 specularTexel = texture(material.specular, TexCoords).rgb;
    vec3 specular = light.specular * spec * specularTexel;

    vec3 result = ambient + diffuse + specular;
    FragColor = vec4(result, 1.0);
}
