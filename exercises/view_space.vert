#version 330 core
// Exercise 3: Phong in view space. Hand the fragment stage the position, the normal and the
// light's position in view space (the camera at the origin, looking down -z).
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;

out vec3 FragPos;
out vec3 Normal;
out vec3 LightPos;

uniform vec3 lightPos;  // in world space, as the chapter passes it
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    gl_Position = projection * view * model * vec4(aPos, 1.0);
    // TODO: these three in view space (the view matrix on each; the normal through the normal
    // matrix of view * model).
    FragPos = vec3(model * vec4(aPos, 1.0));
    Normal = aNormal;
    LightPos = lightPos;
}
