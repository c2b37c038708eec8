#version 330 core
// The light source's cube is drawn unlit, in the light's colour.
flat in vec3 cubeColor;
#include "output.glsl"
#ifdef BARYCENTRIC_EDGES
#include "edges.glsl"
in vec3 vBarycentric;
#endif

out vec4 FragColor;

void main() {
#ifdef BARYCENTRIC_EDGES
    if (!ON_TRIANGLE_EDGE(vBarycentric)) discard;
#endif
    FragColor = vec4(encodeOutput(cubeColor), 1.0);
}
