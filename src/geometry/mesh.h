// Mesh: indexed triangles in the chapter's vertex layout, what both renderers draw.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/mesh_spec.h"
#include "geometry/vertex.h"

namespace phonglab {

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // 3 a triangle, counter-clockwise seen from outside
    // Each vertex's texture coordinates (the Lighting maps chapter's aTexCoords), one per vertex;
    // empty when the mesh has none (an OBJ file without vt). A seam (the sphere's u = 0 and 1)
    // is two vertices at one position.
    std::vector<glm::vec2> uvs;
    // Per triangle: its smooth group. Triangles that share a vertex (position and normal) are in
    // one group, so the colour is continuous inside a group and may jump between groups (the
    // cube's faces, a crease). The reference uses it to tell surfaces apart.
    std::vector<std::uint32_t> groups;
    std::size_t skippedTriangles = 0;  // degenerate ones left out while building
    std::size_t triangleCount() const { return indices.size() / 3; }
};

// The smallest box around every vertex.
struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
};
Bounds boundsOf(std::span<const Vertex> vertices);

// A non-indexed triangle list as a mesh: vertex i is index i (the chapter's cube stays its 36
// vertices); the groups are computed. `uvs`: one per vertex, or none.
Mesh meshFromTriangles(std::span<const Vertex> triangles, std::span<const glm::vec2> uvs = {});

// Fills mesh.groups from its indices and vertex values. `uniqueVertices`: no two vertices are
// equal in value (a welded mesh), so indices alone tell shared vertices apart.
void computeGroups(Mesh& mesh, bool uniqueVertices = false);

// How a renderer gets the mesh of a spec; it throws what the loader throws (MeshError).
using MeshSource = std::function<std::shared_ptr<const Mesh>(const MeshSpec&)>;

// The built-in shapes only (a file spec throws MeshError); what tests and the lab's defaults
// use when no file is involved.
std::shared_ptr<const Mesh> builtInMesh(const MeshSpec& spec);

}  // namespace phonglab
