#version 330 core
// Face normals: one normal per triangle, the cross product of its edges in the lighting space.
// It needs no normal attribute and no normal matrix: the positions are already transformed.
// Under vertex evaluation the three vertices are lit here, with the face normal.
#include "lighting.glsl"
#include "blocks.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in VertexData {
    vec3 fragPos;
    vec3 normal;
    vec3 lightingColor;
} gsIn[];

out VertexData {
    vec3 fragPos;
    vec3 normal;
    vec3 lightingColor;
} gsOut;

void main() {
    vec3 faceNormal = object.faceSign * normalize(cross(gsIn[1].fragPos - gsIn[0].fragPos,
                                                        gsIn[2].fragPos - gsIn[0].fragPos));
    for (int i = 0; i < 3; ++i) {
        gsOut.fragPos = gsIn[i].fragPos;
        gsOut.normal = faceNormal;
#ifdef EVALUATE_VERTEX
        gsOut.lightingColor = vertexLighting(gsIn[i].fragPos, faceNormal);
#else
        gsOut.lightingColor = gsIn[i].lightingColor;
#endif
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
