#version 330 core
// Exercise 4: Gouraud shading. The lighting is computed here, once per vertex, and the colour
// is interpolated across each triangle. The ambient term is done.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;

out vec3 LightingColor;  // the lit colour of the vertex, before the object's colour

uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    gl_Position = projection * view * model * vec4(aPos, 1.0);

    vec3 Position = vec3(model * vec4(aPos, 1.0));
    vec3 Normal = mat3(transpose(inverse(model))) * aNormal;

    float ambientStrength = 0.1;
    vec3 ambient = ambientStrength * lightColor;

    // TODO: the diffuse and specular terms at this vertex, as the fragment shader of the
    // chapter computes them (the chapter's Gouraud uses a specular strength of 1.0, power 32).
    vec3 diffuse = vec3(0.0);
    vec3 specular = vec3(0.0);

    LightingColor = ambient + diffuse + specular;
}
