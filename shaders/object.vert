#version 330 core
// The lit object's vertex stage: the chapter's default.vert, for every shading variant.
// Variant defines (set by the renderer): VIEW_SPACE, EVALUATE_VERTEX, FACE_NORMALS.
#include "lighting.glsl"
#include "blocks.glsl"

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

out VertexData {
    vec3 fragPos;        // the chapter's FragPos, in the lighting space
    vec3 normal;         // the chapter's Normal, in the lighting space
    vec3 lightingColor;  // Gouraud: the light computed here, per vertex
} vsOut;

void main() {
    vec4 worldPos = object.model * vec4(aPos, 1.0);
#ifdef VIEW_SPACE
    vsOut.fragPos = vec3(frame.view * worldPos);
#else
    vsOut.fragPos = vec3(worldPos);
#endif
    vsOut.normal = object.normalMatrix * aNormal;
#if defined(EVALUATE_VERTEX) && !defined(FACE_NORMALS)
    vsOut.lightingColor = vertexLighting(vsOut.fragPos, vsOut.normal);
#else
    vsOut.lightingColor = vec3(0.0);  // face normals: the geometry stage lights the vertices
#endif
    gl_Position = frame.projection * frame.view * worldPos;
}
