// The interleaved vertex layout of the chapter: position then normal, stride 6 floats.
#pragma once

#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace phonglab {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
};
static_assert(sizeof(Vertex) == 6 * sizeof(float), "the chapter's stride is 6 floats");

// A non-indexed triangle list: vertices 3i, 3i+1, 3i+2 form triangle i.
using TriangleList = std::vector<Vertex>;

// Flips any triangle whose winding disagrees with its stored normal, so that every triangle is
// counter-clockwise seen from the side its normal points to (what back-face culling assumes).
TriangleList rewoundToMatchNormals(std::span<const Vertex> triangles);

// The number of triangles wound clockwise when seen from the side their normals point to.
int countClockwiseTriangles(std::span<const Vertex> triangles);

}  // namespace phonglab
