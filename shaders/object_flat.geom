#version 330 core
// Face normals: one normal per triangle, the cross product of its edges in the lighting space.
// It needs no normal attribute and no normal matrix: the positions are already transformed.
// Under vertex evaluation the three vertices are lit here, with the face normal.
#include "light_sums.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in VertexData {
    vec3 fragPos;
    vec3 normal;
    vec3 lightingColor;
    flat vec4 colorAmbient;
    flat vec4 terms;
} gsIn[];

out VertexData {
    vec3 fragPos;
    vec3 normal;
    vec3 lightingColor;
    flat vec4 colorAmbient;
    flat vec4 terms;
} gsOut;

void main() {
    // terms.w: -1 when the model matrix mirrors, so the edges' cross product points inwards.
    vec3 faceNormal = gsIn[0].terms.w * normalize(cross(gsIn[1].fragPos - gsIn[0].fragPos,
                                                        gsIn[2].fragPos - gsIn[0].fragPos));
    for (int i = 0; i < 3; ++i) {
        gsOut.fragPos = gsIn[i].fragPos;
        gsOut.normal = faceNormal;
        gsOut.colorAmbient = gsIn[i].colorAmbient;
        gsOut.terms = gsIn[i].terms;
#ifdef EVALUATE_VERTEX
        gsOut.lightingColor = vertexLighting(materialOf(gsIn[i].colorAmbient, gsIn[i].terms),
                                             gsIn[i].fragPos, faceNormal);
#else
        gsOut.lightingColor = gsIn[i].lightingColor;
#endif
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
