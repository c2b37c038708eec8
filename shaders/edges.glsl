// Barycentric edges: what an OpenGL ES (WebGL2) context draws where desktop GL would use
// glPolygonMode(GL_LINE). The mesh has a vertex per triangle corner (the renderer's corner
// meshes, indices 0, 1, 2, 3, ...), so an index's remainder by 3 is its corner; a fragment is on
// an edge when one of its barycentric coordinates is within half a pixel of 0, which with the
// neighbouring triangle's half gives lines about one pixel wide.

vec3 cornerBarycentric(int index) {
    int corner = index - 3 * (index / 3);
    return vec3(corner == 0 ? 1.0 : 0.0, corner == 1 ? 1.0 : 0.0, corner == 2 ? 1.0 : 0.0);
}

// A macro, not a function: fwidth exists in fragment stages only, and the vertex stages include
// this file too.
#define ON_TRIANGLE_EDGE(barycentric) any(lessThan(barycentric, 0.5 * fwidth(barycentric)))
