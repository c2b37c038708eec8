// The occlusion buffer hides only what is wholly behind whole-cell occluders.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "geometry/frustum.h"
#include "geometry/mesh.h"
#include "geometry/mesh_spec.h"
#include "geometry/occlusion_buffer.h"

namespace phonglab {
namespace {

const glm::mat4 kProjection = glm::perspective(glm::radians(45.0f), 4.0f / 3.0f, 0.1f, 100.0f);

// A box from (x0, y0) to (x1, y1) across, from view depth d0 to d1: its eight corners.
std::vector<glm::vec3> box(float x0, float y0, float x1, float y1, float d0, float d1) {
    std::vector<glm::vec3> out;
    for (int i = 0; i < 8; ++i) {
        out.emplace_back(i & 1 ? x1 : x0, i & 2 ? y1 : y0, i & 4 ? -d1 : -d0);
    }
    return out;
}

OcclusionBuffer buffer() {
    OcclusionBuffer b;
    b.reset(800, 600, 4, kProjection);
    return b;
}

TEST(OcclusionBuffer, NothingIsHiddenByAnEmptyBuffer) {
    const OcclusionBuffer b = buffer();
    EXPECT_EQ(b.width(), 200);
    EXPECT_EQ(b.height(), 150);
    EXPECT_TRUE(b.maySee({0, 0, -10}, 1));
}

TEST(OcclusionBuffer, ABoxHidesWhatIsBehindItAndNotWhatIsInFront) {
    OcclusionBuffer b = buffer();
    b.addConvex(box(-1.5f, -1.5f, 1.5f, 1.5f, 5, 5.2f));
    EXPECT_FALSE(b.maySee({0, 0, -10}, 1));    // behind, within the box's outline
    EXPECT_TRUE(b.maySee({0, 0, -3}, 1));      // in front
    EXPECT_TRUE(b.maySee({0, 0, -5.8f}, 1));   // its nearest point is in front of the box's back
    EXPECT_TRUE(b.maySee({2.5f, 0, -10}, 1));  // reaches past the box's edge on screen
    // The cells the outline covers whole hold the box's farthest depth (its back); the others,
    // nothing; the centre of the screen is covered, the diagonal included.
    EXPECT_FLOAT_EQ(b.depthAt(100, 75), 5.2f);
    EXPECT_FLOAT_EQ(b.depthAt(110, 85), 5.2f);
    EXPECT_TRUE(std::isinf(b.depthAt(0, 0)));
}

TEST(OcclusionBuffer, AnObjectOffTheViewportChangesNothing) {
    OcclusionBuffer b = buffer();
    b.addConvex(box(50, 50, 60, 60, 5, 6));
    b.addConvex(box(-60, -60, -50, -50, 5, 6));
    for (int y = 0; y < b.height(); ++y) {
        for (int x = 0; x < b.width(); ++x) ASSERT_TRUE(std::isinf(b.depthAt(x, y)));
    }
}

TEST(OcclusionBuffer, AnObjectThroughTheNearPlaneIsLeftOut) {
    OcclusionBuffer b = buffer();
    b.addConvex(box(-1, -1, 1, 1, 0.05f, 5));
    EXPECT_TRUE(b.maySee({0, 0, -10}, 1));
}

TEST(OcclusionBuffer, ASphereThroughTheNearPlaneIsAlwaysSeen) {
    OcclusionBuffer b = buffer();
    b.addConvex(box(-1, -1, 1, 1, 0.2f, 0.3f));
    EXPECT_TRUE(b.maySee({0, 0, -0.15f}, 0.1f));
}

// Two boxes side by side, a gap between them: a sphere behind the gap is seen.
TEST(OcclusionBuffer, ASphereBehindAGapIsSeen) {
    OcclusionBuffer b = buffer();
    b.addConvex(box(-4, -2, -0.1f, 2, 5, 5.5f));
    b.addConvex(box(0.1f, -2, 4, 2, 5, 5.5f));
    EXPECT_FALSE(b.maySee({-2, 0, -10}, 0.5f));
    EXPECT_FALSE(b.maySee({2, 0, -10}, 0.5f));
    EXPECT_TRUE(b.maySee({0, 0, -10}, 0.5f));
}

Mesh cubeMesh() {
    Mesh m;
    m.vertices = {Vertex{{-1, -1, -1}, {}}, {{1, -1, -1}, {}}, {{1, 1, -1}, {}}, {{-1, 1, -1}, {}},
                  {{-1, -1, 1}, {}},        {{1, -1, 1}, {}},  {{1, 1, 1}, {}},  {{-1, 1, 1}, {}}};
    m.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                 3, 6, 2, 3, 7, 6, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
    return m;
}

TEST(OcclusionBuffer, OnlyClosedConvexMeshesAreOccluders) {
    EXPECT_EQ(convexOccluderPoints(cubeMesh(), 64).size(), 8u);
    EXPECT_TRUE(convexOccluderPoints(cubeMesh(), 7).empty());  // too many points
    Mesh open = cubeMesh();
    open.indices.resize(30);  // one face missing
    EXPECT_TRUE(convexOccluderPoints(open, 64).empty());
    Mesh dented = cubeMesh();
    dented.vertices[6].position = {0.2f, 0.2f, 0.2f};  // a corner pushed inside
    EXPECT_TRUE(convexOccluderPoints(dented, 64).empty());
    // The chapter's cube, 36 vertices of 8 positions.
    EXPECT_EQ(convexOccluderPoints(*builtInMesh(MeshSpec{}), 64).size(), 8u);
}

TEST(Frustum, KeepsWhatTouchesTheViewAndDropsWhatIsWhollyOutside) {
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    const Frustum f(kProjection * view);
    EXPECT_TRUE(f.maySee({0, 0, 0}, 0.5f));
    EXPECT_FALSE(f.maySee({0, 0, 10}, 1.0f));    // behind the camera
    EXPECT_FALSE(f.maySee({100, 0, 0}, 1.0f));   // far to the right
    EXPECT_TRUE(f.maySee({100, 0, 0}, 200.0f));  // big enough to reach in
    EXPECT_FALSE(f.maySee({0, 0, -200}, 1.0f));  // past the far plane
    EXPECT_TRUE(f.maySee({0, 0, -95}, 1.0f));    // inside, near the far plane
}

}  // namespace
}  // namespace phonglab
