// A UV sphere of radius 0.5: smooth normals that are not along the axes, so that the normal
// matrix (and Gouraud's per-vertex lighting) visibly matter.
#pragma once

#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "geometry/vertex.h"

namespace phonglab {

// slices around the y axis, stacks from pole to pole; triangles counter-clockwise from outside.
TriangleList makeUvSphere(int slices, int stacks);

// Each vertex's texture coordinates, in makeUvSphere's order: u = slice / slices around y
// (1 at the seam's second copy), v = stack / stacks from the top pole (a pole vertex at its
// triangle's middle slice).
std::vector<glm::vec2> makeUvSphereTexCoords(int slices, int stacks);
// The sphere phonglab draws: 32 slices, 16 stacks (2880 vertices, 960 triangles).
std::span<const Vertex> sphereVertices();
std::span<const glm::vec2> sphereTexCoords();

}  // namespace phonglab
