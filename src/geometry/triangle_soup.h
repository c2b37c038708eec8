// TriangleSoup: positions and triangles before a mesh has its final normals; what shapes and
// loaders produce and what the normal generators read.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/mesh.h"

namespace phonglab {

// A mesh that cannot be made: a file's problem (named with its line by the loader), or none
// of its triangles is usable.
class MeshError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct TriangleSoup {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> triangles;  // 3 position indices a triangle
    // 3 a triangle when the source has normals; a zero vector where a corner has none.
    std::vector<glm::vec3> cornerNormals;
    // 3 a triangle when the source has texture coordinates; empty when it has none.
    std::vector<glm::vec2> cornerUvs;
    std::size_t triangleCount() const { return triangles.size() / 3; }
};

// Merges positions that are equal bit for bit, so that smoothing sees neighbours across seams.
void weldPositions(TriangleSoup& soup);

// Drops triangles with a repeated corner or no area; returns how many.
std::size_t dropDegenerate(TriangleSoup& soup);

// Centres the positions' bounding box at the origin and scales its largest side to 1.
void fitToUnitCube(TriangleSoup& soup);

// Whether every corner has a normal.
bool hasAllNormals(const TriangleSoup& soup);

// The mesh with the soup's own corner normals (missing ones are smoothed as by smoothMesh).
Mesh meshWithOwnNormals(const TriangleSoup& soup, float creaseDegrees);
// Each triangle lit with its own normal (from its winding).
Mesh flatMesh(const TriangleSoup& soup);
// Each corner's normal averages the faces around its position, weighted by area times the
// corner's angle, over the faces within creaseDegrees of the corner's own face.
Mesh smoothMesh(const TriangleSoup& soup, float creaseDegrees);

// The mesh a spec asks for, from its soup: normals as spec.normals says, degenerate triangles
// dropped and counted. Throws MeshError when no triangle is left.
Mesh buildMesh(TriangleSoup soup, const MeshSpec& spec, const std::string& name);

// A triangle list as a soup (positions welded, normals kept; `uvs`, one per vertex, kept).
TriangleSoup soupFromTriangles(std::span<const Vertex> triangles,
                               std::span<const glm::vec2> uvs = {});

}  // namespace phonglab
