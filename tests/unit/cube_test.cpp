// The chapter's cube data: its layout, its inconsistent winding, and the rewound copy.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "geometry/cube.h"

namespace phonglab {
namespace {

TEST(Cube, HasThirtySixVerticesOfPositionAndNormal) {
    EXPECT_EQ(seedCubeVertices().size(), 36u);
    EXPECT_EQ(cubeVertices().size(), 36u);
    EXPECT_EQ(sizeof(Vertex), 6 * sizeof(float));
    for (const Vertex& v : seedCubeVertices()) {
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
        EXPECT_NEAR(
            std::max({std::abs(v.position.x), std::abs(v.position.y), std::abs(v.position.z)}),
            0.5f, 1e-6f);
        EXPECT_GT(glm::dot(v.normal, v.position), 0.0f) << "normals point outwards";
    }
}

TEST(Cube, TheChaptersDataHasThreeFacesWoundClockwise) {
    // Front (-z), right (+x) and top (+y): two triangles each.
    EXPECT_EQ(countClockwiseTriangles(seedCubeVertices()), 6);
}

TEST(Cube, RewoundCubeIsCounterClockwiseAndHasTheSameTriangles) {
    EXPECT_EQ(countClockwiseTriangles(cubeVertices()), 0);
    const auto seed = seedCubeVertices();
    const auto fixed = cubeVertices();
    for (std::size_t t = 0; t < 12; ++t) {
        auto key = [](const Vertex& v) {
            return std::make_tuple(v.position.x, v.position.y, v.position.z);
        };
        std::multiset<std::tuple<float, float, float>> a, b;
        for (int k = 0; k < 3; ++k) {
            a.insert(key(seed[t * 3 + k]));
            b.insert(key(fixed[t * 3 + k]));
            EXPECT_EQ(seed[t * 3 + k].normal, fixed[t * 3 + k].normal);
        }
        EXPECT_EQ(a, b) << "triangle " << t;
    }
}

}  // namespace
}  // namespace phonglab
