// Which mesh stands in for the lit object: the chapter's cube, or a sphere with smooth normals.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>

#include "geometry/vertex.h"

namespace phonglab {

enum class MeshKind { Cube, Sphere };

inline constexpr std::array<std::string_view, 2> kMeshKindNames = {"cube", "sphere"};
constexpr std::string_view name(MeshKind m) {
    return kMeshKindNames[static_cast<int>(m)];
}
std::optional<MeshKind> parseMeshKind(std::string_view text);

// The triangles of a mesh kind (the rewound cube, or the 32 x 16 sphere).
std::span<const Vertex> meshVertices(MeshKind kind);

}  // namespace phonglab
