// UV sphere tessellation.
#include "geometry/sphere.h"

#include <cmath>
#include <numbers>

namespace phonglab {

namespace {

Vertex pointAt(int slice, int stack, int slices, int stacks) {
    // Poles and the seam are made exact, so that neighbouring triangles share their vertices
    // bit for bit and the mesh is watertight.
    if (stack == 0) return {{0.0f, 0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}};
    if (stack == stacks) return {{0.0f, -0.5f, 0.0f}, {0.0f, -1.0f, 0.0f}};
    const double theta = 2.0 * std::numbers::pi * (slice % slices) / slices;  // around y
    const double phi = std::numbers::pi * stack / stacks;                     // from +y down to -y
    const glm::vec3 n(static_cast<float>(std::sin(phi) * std::cos(theta)),
                      static_cast<float>(std::cos(phi)),
                      static_cast<float>(-std::sin(phi) * std::sin(theta)));
    return {0.5f * n, n};
}
}  // namespace

TriangleList makeUvSphere(int slices, int stacks) {
    TriangleList out;
    for (int j = 0; j < stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
            const Vertex a = pointAt(i, j, slices, stacks);
            const Vertex b = pointAt(i, j + 1, slices, stacks);
            const Vertex c = pointAt(i + 1, j + 1, slices, stacks);
            const Vertex d = pointAt(i + 1, j, slices, stacks);
            // The pole rows would give degenerate triangles; each keeps only its real one.
            if (j != 0) out.insert(out.end(), {a, b, d});
            if (j != stacks - 1) out.insert(out.end(), {d, b, c});
        }
    }
    return out;
}

std::vector<glm::vec2> makeUvSphereTexCoords(int slices, int stacks) {
    std::vector<glm::vec2> out;
    auto uv = [&](int slice, int stack, int poleSlice) {
        const bool pole = stack == 0 || stack == stacks;
        return glm::vec2((static_cast<float>(pole ? poleSlice : slice) + (pole ? 0.5f : 0.0f)) /
                             static_cast<float>(slices),
                         static_cast<float>(stack) / static_cast<float>(stacks));
    };
    // The same walk as makeUvSphere, corner for corner.
    for (int j = 0; j < stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
            const glm::vec2 a = uv(i, j, i), b = uv(i, j + 1, i), c = uv(i + 1, j + 1, i),
                            d = uv(i + 1, j, i);
            if (j != 0) out.insert(out.end(), {a, b, d});
            if (j != stacks - 1) out.insert(out.end(), {d, b, c});
        }
    }
    return out;
}

std::span<const glm::vec2> sphereTexCoords() {
    static const std::vector<glm::vec2> uvs = makeUvSphereTexCoords(32, 16);
    return uvs;
}

std::span<const Vertex> sphereVertices() {
    static const TriangleList sphere = makeUvSphere(32, 16);
    return sphere;
}

}  // namespace phonglab
