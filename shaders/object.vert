#version 330 core
// The lit object's vertex stage: the chapter's default.vert, for every shading model.
// Variant defines (set by the renderer): VIEW_SPACE, GOURAUD.
#include "lighting.glsl"

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
// transpose(inverse(mat3(model))), or of view * model in view space: computed once on the CPU.
uniform mat3 normalMatrix;
// In the lighting space: world, or view (where the viewer sits at the origin).
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform PhongParams phong;

out VertexData {
    vec3 fragPos;        // the chapter's FragPos, in the lighting space
    vec3 normal;         // the chapter's Normal, in the lighting space
    vec3 lightingColor;  // Gouraud: the light computed here, per vertex
} vsOut;

void main() {
    vec4 worldPos = model * vec4(aPos, 1.0);
#ifdef VIEW_SPACE
    vsOut.fragPos = vec3(view * worldPos);
#else
    vsOut.fragPos = vec3(worldPos);
#endif
    vsOut.normal = normalMatrix * aNormal;
#ifdef GOURAUD
    ShadingVectors v = vectorsAt(vsOut.fragPos, vsOut.normal, lightPos, viewPos);
    vsOut.lightingColor = lightContribution(phong, v, lightColor, false);
#else
    vsOut.lightingColor = vec3(0.0);
#endif
    gl_Position = projection * view * worldPos;
}
