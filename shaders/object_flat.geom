#version 330 core
// Flat shading: one normal per triangle, the cross product of its edges in the lighting space.
// It needs no normal attribute and no normal matrix: the positions are already transformed.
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
    vec3 faceNormal = normalize(cross(gsIn[1].fragPos - gsIn[0].fragPos,
                                      gsIn[2].fragPos - gsIn[0].fragPos));
    for (int i = 0; i < 3; ++i) {
        gsOut.fragPos = gsIn[i].fragPos;
        gsOut.normal = faceNormal;
        gsOut.lightingColor = gsIn[i].lightingColor;
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
