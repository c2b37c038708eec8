#version 330 core
// The light source's cube: positions only, read from the lit object's VBO with stride 6.
// The same program draws the objects' edges (EDGE_COLOR: one colour for all). NAIVE: the
// chapter's way, its uniforms set by name for every draw.
#include "blocks.glsl"

layout(location = LOCATION_POSITION) in vec3 aPos;  // src/render/vertex_layout.h

#ifdef NAIVE
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 color;
#else
#include "instance.glsl"
#endif

flat out vec3 cubeColor;
#ifdef BARYCENTRIC_EDGES
#include "edges.glsl"
out vec3 vBarycentric;  // the edges in an ES context: corner meshes, edges.glsl
#endif

void main() {
#ifdef NAIVE
    gl_Position = projection * view * model * vec4(aPos, 1.0);
    cubeColor = color;
#else
    gl_Position = frame.projection * frame.view * instanceModel * vec4(aPos, 1.0);
    cubeColor = instanceTintSign.rgb;
#endif
#ifdef EDGE_COLOR
    cubeColor = EDGE_COLOR;
#endif
#ifdef BARYCENTRIC_EDGES
    vBarycentric = cornerBarycentric(gl_VertexID);
#endif
}
