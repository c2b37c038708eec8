// The CPU reference on scenes whose pixels can be worked out by hand.
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "geometry/cube.h"
#include "reference/reference_renderer.h"
#include "support/shading_shorthand.h"

namespace phonglab {
namespace {

std::uint8_t unorm(float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

Scene headOn() {
    Scene s;
    s.width = 64;
    s.height = 48;
    s.camera.position = {0.0f, 0.0f, 3.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.lights[0].position = {0.0f, 0.0f, 2.0f};
    s.lightCubes = false;
    return s;
}

TEST(ReferenceRenderer, TheCentrePixelOfAHeadOnFaceIsTheHandComputedPhongColour) {
    Scene s = headOn();
    s.width = 65;  // odd sizes put a pixel centre exactly on the axis
    s.height = 49;
    const ReferenceImage ref = renderReference(s);
    const Rgba8 c = ref.color.at(32, 24);
    // At (0, 0, 0.5): N = L = V = +z. ambient 0.5 + diffuse 1 + specular 0.5 = 2, times the
    // object colour (1, 0.5, 0.31), clamped: (1, 1, 0.62).
    EXPECT_EQ(c.r, 255);
    EXPECT_EQ(c.g, 255);
    EXPECT_EQ(c.b, unorm(0.62f));
    EXPECT_EQ(ref.surfaceAt(32, 24).kind(), SurfaceKind::Object);
}

TEST(ReferenceRenderer, DarkerAwayFromTheLightAndBackgroundOutside) {
    Scene s = headOn();
    s.materials[0].specular = 0.0f;
    s.materials[0].ambient = 0.1f;
    s.materials[0].diffuse = 0.5f;
    const ReferenceImage ref = renderReference(s);
    // The face spans about a third of the view; its centre is brighter than near its edge.
    EXPECT_GT(ref.color.at(32, 24).r, ref.color.at(24, 24).r);
    EXPECT_EQ(ref.surfaceAt(0, 0).kind(), SurfaceKind::Background);
    EXPECT_EQ(ref.color.at(0, 0).r, unorm(0.1f));
}

TEST(ReferenceRenderer, RowZeroIsTheTopOfTheImage) {
    Scene s = headOn();
    s.lightCubes = true;
    s.lights[0].position = {0.0f, 1.1f, 0.0f};  // above the cube
    const ReferenceImage ref = renderReference(s);
    int lightRowsTop = 0, lightRowsBottom = 0;
    for (int y = 0; y < s.height; ++y) {
        for (int x = 0; x < s.width; ++x) {
            if (ref.surfaceAt(x, y).kind() != SurfaceKind::LightCube) continue;
            (y < s.height / 2 ? lightRowsTop : lightRowsBottom)++;
        }
    }
    EXPECT_GT(lightRowsTop, 10);
    EXPECT_EQ(lightRowsBottom, 0);
}

TEST(ReferenceRenderer, GouraudInterpolatesVertexColoursAndLosesTheCentreHighlight) {
    Scene s = headOn();
    s.width = 65;
    s.height = 49;
    s.materials[0].shininess = 64.0f;
    s.materials[0].color = glm::vec3(0.3f);  // keep the highlight below clamping
    const Rgba8 phong = renderReference(s).color.at(32, 24);
    test::useShading(s, "gouraud");
    const Rgba8 gouraud = renderReference(s).color.at(32, 24);
    // Per fragment the highlight sits in the face's middle; per vertex it is computed only at
    // the corners, where R.V is far from 1, so the middle is much darker (exercise 4).
    EXPECT_GT(phong.r, gouraud.r + 20);
}

TEST(ReferenceRenderer, FlatEqualsPhongOnTheCubeBecauseItsNormalsAreFaceNormals) {
    Scene s;
    s.width = 80;
    s.height = 60;
    const Image phong = renderReference(s).color;
    test::useShading(s, "flat");
    const Image flat = renderReference(s).color;
    int maxDiff = 0;
    for (int y = 0; y < 60; ++y) {
        for (int x = 0; x < 80; ++x)
            maxDiff = std::max(maxDiff, std::abs(phong.at(x, y).r - flat.at(x, y).r));
    }
    EXPECT_LE(maxDiff, 1);
}

TEST(ReferenceRenderer, NothingBehindTheCameraOrPastTheFarPlane) {
    Scene s = headOn();
    s.camera.target = {0.0f, 0.0f, 10.0f};  // looking away from the cube
    const ReferenceImage ref = renderReference(s);
    for (const SurfaceId& id : ref.surfaces) ASSERT_EQ(id.kind(), SurfaceKind::Background);
    s = headOn();
    s.camera.position = {0.0f, 0.0f, 150.0f};  // the cube is beyond far = 100
    const ReferenceImage far = renderReference(s);
    for (const SurfaceId& id : far.surfaces) ASSERT_EQ(id.kind(), SurfaceKind::Background);
}

}  // namespace
}  // namespace phonglab
