// The chapter's unit cube: 36 vertices of position and normal.
#pragma once

#include <span>

#include <glm/vec2.hpp>

#include "geometry/vertex.h"

namespace phonglab {

// The vertex data exactly as the chapter prints it. Three of its faces (front, right, top) are
// wound clockwise, which is harmless without culling and wrong with it.
std::span<const Vertex> seedCubeVertices();

// The same 36 vertices with every triangle counter-clockwise from outside: what phonglab draws,
// so that back faces can be culled and flat normals can come from the winding.
std::span<const Vertex> cubeVertices();

// The Lighting maps chapter's texture coordinates of the seed's 36 vertices (each face 0..1),
// and the same in cubeVertices' order (a rewound triangle's corners keep their own).
std::span<const glm::vec2> seedCubeTexCoords();
std::span<const glm::vec2> cubeTexCoords();
// The six outward face normals, for figures computed over the cube's faces.
std::span<const glm::vec3> cubeFaceNormals();

}  // namespace phonglab
