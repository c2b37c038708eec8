#version 330 core
// The lit object's vertex stage: the chapter's default.vert, for every shading variant.
// Variant defines (set by the renderer): VIEW_SPACE, EVALUATE_VERTEX, FACE_NORMALS, NAIVE.
// By default the object comes from per-instance attributes, its normal matrix computed on the
// CPU; NAIVE is the chapter's way, kept as the baseline: uniforms set by name for every draw and
// the normal matrix inverted here, for every vertex.
#include "light_sums.glsl"

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

#ifdef NAIVE
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform Material material;
uniform float faceSign;
uniform bool useNormalMatrix;  // off: mat3(model), the mistake the chapter warns about
#else
#include "instance.glsl"
#endif

out VertexData {
    vec3 fragPos;        // the chapter's FragPos, in the lighting space
    vec3 normal;         // the chapter's Normal, in the lighting space
    vec3 lightingColor;  // Gouraud: the light computed here, per vertex
    flat vec4 colorAmbient;
    flat vec4 terms;
} vsOut;

void main() {
#ifdef NAIVE
    vec4 worldPos = model * vec4(aPos, 1.0);
#ifdef VIEW_SPACE
    mat3 toLighting = mat3(view * model);
#else
    mat3 toLighting = mat3(model);
#endif
    mat3 normalMatrix = useNormalMatrix ? transpose(inverse(toLighting)) : toLighting;
    vsOut.colorAmbient = vec4(material.color, material.ambient);
    vsOut.terms = vec4(material.diffuse, material.specular, material.shininess, faceSign);
    mat4 viewProjection = projection * view;
#else
    vec4 worldPos = instanceModel * vec4(aPos, 1.0);
    mat3 normalMatrix = instanceNormalMatrix;
    vsOut.colorAmbient = instanceColorAmbient;
    vsOut.terms = instanceTerms;
    mat4 viewProjection = frame.projection * frame.view;
#endif
#ifdef VIEW_SPACE
    vsOut.fragPos = vec3(frame.view * worldPos);
#else
    vsOut.fragPos = vec3(worldPos);
#endif
    vsOut.normal = normalMatrix * aNormal;
#if defined(EVALUATE_VERTEX) && !defined(FACE_NORMALS)
    vsOut.lightingColor = vertexLighting(materialOf(vsOut.colorAmbient, vsOut.terms),
                                         vsOut.fragPos, vsOut.normal);
#else
    vsOut.lightingColor = vec3(0.0);  // face normals: the geometry stage lights the vertices
#endif
    gl_Position = viewProjection * worldPos;
}
