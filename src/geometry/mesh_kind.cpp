// Mesh kind names and lookup.
#include "geometry/mesh_kind.h"

#include "geometry/cube.h"
#include "geometry/sphere.h"

namespace phonglab {

std::optional<MeshKind> parseMeshKind(std::string_view text) {
    for (std::size_t i = 0; i < kMeshKindNames.size(); ++i) {
        if (kMeshKindNames[i] == text) return static_cast<MeshKind>(i);
    }
    return std::nullopt;
}

std::span<const Vertex> meshVertices(MeshKind kind) {
    return kind == MeshKind::Sphere ? sphereVertices() : cubeVertices();
}

}  // namespace phonglab
