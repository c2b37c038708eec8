// Winding checks and repair for triangle lists.
#include "geometry/vertex.h"

#include <utility>

#include <glm/geometric.hpp>

namespace phonglab {

namespace {
bool isClockwise(const Vertex& a, const Vertex& b, const Vertex& c) {
    const glm::vec3 geometric = glm::cross(b.position - a.position, c.position - a.position);
    return glm::dot(geometric, a.normal + b.normal + c.normal) < 0.0f;
}
}  // namespace

TriangleList rewoundToMatchNormals(std::span<const Vertex> triangles) {
    TriangleList out(triangles.begin(), triangles.end());
    for (std::size_t i = 0; i + 2 < out.size(); i += 3) {
        if (isClockwise(out[i], out[i + 1], out[i + 2])) std::swap(out[i + 1], out[i + 2]);
    }
    return out;
}

int countClockwiseTriangles(std::span<const Vertex> triangles) {
    int count = 0;
    for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
        if (isClockwise(triangles[i], triangles[i + 1], triangles[i + 2])) ++count;
    }
    return count;
}

}  // namespace phonglab
