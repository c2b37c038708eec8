#version 330 core
// The lit object's vertex stage: the chapter's default.vert, for every shading variant.
// Variant defines (set by the renderer): VIEW_SPACE, EVALUATE_VERTEX, FACE_NORMALS, NAIVE, MAPS,
// WIREFRAME (an ES context's wireframe: only the triangles' edges are kept, edges.glsl).
// FACE_NORMALS: the mesh has a vertex per triangle corner carrying the triangle's other two
// corners, so the triangle's normal is computed here, the same for its three vertices, with no
// geometry stage (WebGL2 has none).
// By default the object comes from per-instance attributes, its normal matrix computed on the
// CPU; NAIVE is the chapter's way, kept as the baseline: uniforms set by name for every draw and
// the normal matrix inverted here, for every vertex.
#include "light_sums.glsl"

// LOCATION_*: the attribute locations, defined by the renderer (src/render/vertex_layout.h).
layout(location = LOCATION_POSITION) in vec3 aPos;
layout(location = LOCATION_NORMAL) in vec3 aNormal;
#if TEX_COORDS
layout(location = LOCATION_TEX_COORD) in vec2 aTexCoords;  // the Lighting maps chapter's
#endif
#ifdef FACE_NORMALS
layout(location = LOCATION_SECOND_CORNER) in vec3 aSecond;  // the triangle's next corner, in its winding order
layout(location = LOCATION_THIRD_CORNER) in vec3 aThird;    // and the one after
#endif

#ifdef NAIVE
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform float materialIndex;  // into the material block
uniform vec4 tintSign;         // the colour's tint (a grid copy's), the face sign
uniform bool useNormalMatrix;  // off: mat3(model), the mistake the chapter warns about
#else
#include "instance.glsl"
#endif

// Plain varyings, not an interface block: GLSL ES 3.00 (WebGL2) has none between stages.
out vec3 vFragPos;             // the chapter's FragPos, in the lighting space
out vec3 vNormal;              // the chapter's Normal, in the lighting space
out vec3 vLightingColor;       // Gouraud: the light computed here, per vertex
// The object's material, looked up here once a vertex rather than once a fragment (a flat
// struct: its members are MATERIAL_FIELDS, whatever they are).
flat out Material vMaterial;
#if TEX_COORDS
out vec2 vTexCoords;  // the chapter's TexCoords
flat out vec3 vTint;  // a grid copy's tint, which the maps' texels take as the colours they replace
#endif
#ifdef WIREFRAME
#include "edges.glsl"
out vec3 vBarycentric;  // an ES context's wireframe (edges.glsl)
#endif

void main() {
#ifdef NAIVE
    mat4 toWorld = model;
#ifdef VIEW_SPACE
    mat3 toLighting = mat3(view * model);
#else
    mat3 toLighting = mat3(model);
#endif
    mat3 normalMatrix = useNormalMatrix ? transpose(inverse(toLighting)) : toLighting;
    float material = materialIndex;
    vec4 tint = tintSign;
    mat4 viewProjection = projection * view;
    mat4 worldToView = view;
#else
    mat4 toWorld = instanceModel;
    mat3 normalMatrix = instanceNormalMatrix;
    float material = instanceMaterial;
    vec4 tint = instanceTintSign;
    mat4 viewProjection = frame.projection * frame.view;
    mat4 worldToView = frame.view;
#endif
    vMaterial = materialOf(material, tint.rgb);
#if TEX_COORDS
    vTexCoords = aTexCoords;
    vTint = tint.rgb;
#endif
    vec4 worldPos = toWorld * vec4(aPos, 1.0);
#ifdef VIEW_SPACE
    mat4 toLightingSpace = worldToView * toWorld;
#else
    mat4 toLightingSpace = toWorld;
#endif
    vFragPos = vec3(toLightingSpace * vec4(aPos, 1.0));
#ifdef FACE_NORMALS
    // The cross product of the triangle's edges in the lighting space: no normal attribute and
    // no normal matrix. tint.w is -1 when the model matrix mirrors, which turns the edges'
    // cross product inwards.
    vec3 second = vec3(toLightingSpace * vec4(aSecond, 1.0));
    vec3 third = vec3(toLightingSpace * vec4(aThird, 1.0));
    vNormal = tint.w * normalize(cross(second - vFragPos, third - vFragPos));
#else
    vNormal = normalMatrix * aNormal;
#endif
#ifdef EVALUATE_VERTEX
    vLightingColor = vertexLighting(vMaterial, vFragPos, vNormal);
#else
    vLightingColor = vec3(0.0);
#endif
#ifdef WIREFRAME
    vBarycentric = cornerBarycentric(gl_VertexID);
#endif
    gl_Position = viewProjection * worldPos;
}
