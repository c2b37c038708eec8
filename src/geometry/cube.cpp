// The chapter's cube data, verbatim, and its rewound copy.
#include "geometry/cube.h"

#include <array>
#include <vector>

namespace phonglab {

namespace {
// clang-format off
constexpr std::array<float, 36 * 6> kSeedCube = {
    // positions          // normals
    -0.5f, -0.5f, -0.5f,  0.0f,  0.0f, -1.0f,
     0.5f, -0.5f, -0.5f,  0.0f,  0.0f, -1.0f,
     0.5f,  0.5f, -0.5f,  0.0f,  0.0f, -1.0f,
     0.5f,  0.5f, -0.5f,  0.0f,  0.0f, -1.0f,
    -0.5f,  0.5f, -0.5f,  0.0f,  0.0f, -1.0f,
    -0.5f, -0.5f, -0.5f,  0.0f,  0.0f, -1.0f,

    -0.5f, -0.5f,  0.5f,  0.0f,  0.0f,  1.0f,
     0.5f, -0.5f,  0.5f,  0.0f,  0.0f,  1.0f,
     0.5f,  0.5f,  0.5f,  0.0f,  0.0f,  1.0f,
     0.5f,  0.5f,  0.5f,  0.0f,  0.0f,  1.0f,
    -0.5f,  0.5f,  0.5f,  0.0f,  0.0f,  1.0f,
    -0.5f, -0.5f,  0.5f,  0.0f,  0.0f,  1.0f,

    -0.5f,  0.5f,  0.5f, -1.0f,  0.0f,  0.0f,
    -0.5f,  0.5f, -0.5f, -1.0f,  0.0f,  0.0f,
    -0.5f, -0.5f, -0.5f, -1.0f,  0.0f,  0.0f,
    -0.5f, -0.5f, -0.5f, -1.0f,  0.0f,  0.0f,
    -0.5f, -0.5f,  0.5f, -1.0f,  0.0f,  0.0f,
    -0.5f,  0.5f,  0.5f, -1.0f,  0.0f,  0.0f,

     0.5f,  0.5f,  0.5f,  1.0f,  0.0f,  0.0f,
     0.5f,  0.5f, -0.5f,  1.0f,  0.0f,  0.0f,
     0.5f, -0.5f, -0.5f,  1.0f,  0.0f,  0.0f,
     0.5f, -0.5f, -0.5f,  1.0f,  0.0f,  0.0f,
     0.5f, -0.5f,  0.5f,  1.0f,  0.0f,  0.0f,
     0.5f,  0.5f,  0.5f,  1.0f,  0.0f,  0.0f,

    -0.5f, -0.5f, -0.5f,  0.0f, -1.0f,  0.0f,
     0.5f, -0.5f, -0.5f,  0.0f, -1.0f,  0.0f,
     0.5f, -0.5f,  0.5f,  0.0f, -1.0f,  0.0f,
     0.5f, -0.5f,  0.5f,  0.0f, -1.0f,  0.0f,
    -0.5f, -0.5f,  0.5f,  0.0f, -1.0f,  0.0f,
    -0.5f, -0.5f, -0.5f,  0.0f, -1.0f,  0.0f,

    -0.5f,  0.5f, -0.5f,  0.0f,  1.0f,  0.0f,
     0.5f,  0.5f, -0.5f,  0.0f,  1.0f,  0.0f,
     0.5f,  0.5f,  0.5f,  0.0f,  1.0f,  0.0f,
     0.5f,  0.5f,  0.5f,  0.0f,  1.0f,  0.0f,
    -0.5f,  0.5f,  0.5f,  0.0f,  1.0f,  0.0f,
    -0.5f,  0.5f, -0.5f,  0.0f,  1.0f,  0.0f,
};
// clang-format on

// The Lighting maps chapter's cube: its texture coordinates for the vertices above, face by face
// (back, front, left, right, bottom, top).
// clang-format off
constexpr std::array<float, 36 * 2> kSeedCubeTexCoords = {
    0, 0,  1, 0,  1, 1,  1, 1,  0, 1,  0, 0,
    0, 0,  1, 0,  1, 1,  1, 1,  0, 1,  0, 0,
    1, 0,  1, 1,  0, 1,  0, 1,  0, 0,  1, 0,
    1, 0,  1, 1,  0, 1,  0, 1,  0, 0,  1, 0,
    0, 1,  1, 1,  1, 0,  1, 0,  0, 0,  0, 1,
    0, 1,  1, 1,  1, 0,  1, 0,  0, 0,  0, 1,
};
// clang-format on

TriangleList makeSeed() {
    TriangleList v(36);
    for (std::size_t i = 0; i < v.size(); ++i) {
        const float* f = &kSeedCube[i * 6];
        v[i] = {{f[0], f[1], f[2]}, {f[3], f[4], f[5]}};
    }
    return v;
}
}  // namespace

std::span<const Vertex> seedCubeVertices() {
    static const TriangleList seed = makeSeed();
    return seed;
}

std::span<const Vertex> cubeVertices() {
    static const TriangleList rewound = rewoundToMatchNormals(seedCubeVertices());
    return rewound;
}

std::span<const glm::vec2> seedCubeTexCoords() {
    static const std::vector<glm::vec2> uvs = [] {
        std::vector<glm::vec2> out(36);
        for (std::size_t i = 0; i < out.size(); ++i) {
            out[i] = {kSeedCubeTexCoords[i * 2], kSeedCubeTexCoords[i * 2 + 1]};
        }
        return out;
    }();
    return uvs;
}

std::span<const glm::vec2> cubeTexCoords() {
    // Each rewound corner takes the coordinates of the seed's corner at its position in the same
    // triangle (a triangle's three positions differ).
    static const std::vector<glm::vec2> uvs = [] {
        const std::span<const Vertex> seed = seedCubeVertices(), rewound = cubeVertices();
        const std::span<const glm::vec2> seedUvs = seedCubeTexCoords();
        std::vector<glm::vec2> out(rewound.size());
        for (std::size_t c = 0; c < rewound.size(); ++c) {
            const std::size_t t = c / 3 * 3;
            for (std::size_t k = t; k < t + 3; ++k) {
                if (seed[k].position == rewound[c].position) out[c] = seedUvs[k];
            }
        }
        return out;
    }();
    return uvs;
}

std::span<const glm::vec3> cubeFaceNormals() {
    static constexpr std::array<glm::vec3, 6> normals = {glm::vec3{0, 0, -1}, glm::vec3{0, 0, 1},
                                                         glm::vec3{-1, 0, 0}, glm::vec3{1, 0, 0},
                                                         glm::vec3{0, -1, 0}, glm::vec3{0, 1, 0}};
    return normals;
}

}  // namespace phonglab
