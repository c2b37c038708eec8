// Lines over the scene on a real GL driver: the inspected point's arrows, the light's path and
// the triangles' edges change only what they draw, in their own colours.
#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "reference/inspect_arrows.h"
#include "reference/reference_renderer.h"
#include "render/render_image.h"
#include "scene/scene_flags.h"

namespace phonglab {
namespace {

class Overlays : public test::GlTest {};

Rgba8 unorm(const glm::vec3& c) {
    auto u = [](float v) { return static_cast<std::uint8_t>(std::lround(v * 255.0f)); };
    return {u(c.x), u(c.y), u(c.z), 255};
}

// Every pixel where the two images differ, with its colour in `with`.
std::vector<std::pair<std::pair<int, int>, Rgba8>> changed(const Image& with,
                                                           const Image& without) {
    std::vector<std::pair<std::pair<int, int>, Rgba8>> out;
    for (int y = 0; y < with.height(); ++y) {
        for (int x = 0; x < with.width(); ++x) {
            if (!(with.at(x, y) == without.at(x, y))) out.push_back({{x, y}, with.at(x, y)});
        }
    }
    return out;
}

TEST_F(Overlays, InspectArrowsAreDrawnAtThePointInTheirColoursAndNowhereElse) {
    const Scene scene = sceneFromArgs(
        {"--size", "320x240", "--camera", "2.2,1.6,2.6", "--target", "0,0,0", "--no-light-cube"});
    const int px = 160, py = 125;  // on the cube
    OverlayLines overlays;
    overlays.onTop = inspectArrows(scene, px, py);
    ASSERT_EQ(overlays.onTop.size(), 5u * 3u);  // N, L, V, R, H: a shaft and two barbs each
    SceneRenderer renderer;
    const Image with = renderImage(renderer, scene, DrawDescription{}.withOverlays(overlays));
    const Image without = renderImage(renderer, scene);
    const auto diff = changed(with, without);
    ASSERT_GT(diff.size(), 60u);
    // 0.5 world units from a point 3.8 away at 45 degrees of view: well inside 100 pixels.
    std::map<std::uint32_t, int> colours;
    for (const auto& [where, c] : diff) {
        EXPECT_LE(std::hypot(where.first - px, where.second - py), 100.0) << where.first;
        ++colours[(c.r << 16) | (c.g << 8) | c.b];
    }
    // Each arrow's colour is there (N blue, L yellow, V white, R red, H green).
    for (const OverlayLine& l : overlays.onTop) {
        const Rgba8 c = unorm(l.color);
        EXPECT_GT(colours[(c.r << 16) | (c.g << 8) | c.b], 3) << int(c.r) << "," << int(c.g);
    }
    // No arrows where the pixel shows no object.
    EXPECT_TRUE(inspectArrows(scene, 2, 2).empty());
}

TEST_F(Overlays, TheLightPathIsACurveInTheLightsColourHiddenBehindTheObject) {
    Scene scene = sceneFromArgs({"--size", "320x240", "--light-color", "1,0.2,0.2"});
    SceneRenderer renderer;
    const Image without = renderImage(renderer, scene);
    scene.lightPath = true;
    const Image with = renderImage(renderer, scene);
    const auto diff = changed(with, without);
    ASSERT_GT(diff.size(), 300u);
    const ReferenceImage ref = renderReference(scene);
    int onObject = 0;
    for (const auto& [where, c] : diff) {
        EXPECT_EQ(c, (Rgba8{255, 51, 51, 255}));
        onObject += ref.surfaceAt(where.first, where.second).kind() == SurfaceKind::Object;
    }
    // The path passes in front of the cube in places, but most of it is not on the cube.
    EXPECT_LT(onObject, static_cast<int>(diff.size()) / 2);
}

// Desktop GL draws the edges as lines (glPolygonMode); an ES context (WebGL2) as the triangles
// again, keeping the fragments next to an edge (shaders/edges.glsl): both in the edges' colour,
// on the objects only, and with the diagonal of the cube's faces (the Gouraud seam) among them.
void expectEdgesOnTheObjectsOnly() {
    Scene scene = sceneFromArgs({"--size", "320x240", "--shading", "gouraud"});
    SceneRenderer renderer;
    const Image without = renderImage(renderer, scene);
    scene.edges = true;
    const Image with = renderImage(renderer, scene);
    const auto diff = changed(with, without);
    ASSERT_GT(diff.size(), 150u);
    // The +z face's diagonal passes through its centre (the chapter's view looks at it).
    const Image centre =
        renderImage(renderer, sceneFromArgs({"--size", "320x240", "--camera", "0,0,3", "--target",
                                             "0,0,0", "--edges", "on"}));
    int diagonal = 0;
    for (int d = -3; d <= 3; ++d) {
        for (int e = -3; e <= 3; ++e) {
            diagonal += centre.at(160 + d, 120 + e) == unorm({0.1f, 0.12f, 0.25f});
        }
    }
    EXPECT_GE(diagonal, 5) << "no edge through the middle of the face";
    const ReferenceImage ref = renderReference(scene);
    auto nearObject = [&](int x, int y) {
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const int u = std::clamp(x + dx, 0, scene.width - 1);
                const int v = std::clamp(y + dy, 0, scene.height - 1);
                if (ref.surfaceAt(u, v).kind() == SurfaceKind::Object) return true;
            }
        }
        return false;
    };
    for (const auto& [where, c] : diff) {
        EXPECT_EQ(c, unorm({0.1f, 0.12f, 0.25f}));
        // A silhouette edge's line may cover the pixel just outside the object, no further.
        EXPECT_TRUE(nearObject(where.first, where.second)) << where.first << "," << where.second;
    }
}

TEST_F(Overlays, EdgesAreDrawnOnTheObjectsOnly) {
    expectEdgesOnTheObjectsOnly();
}

class EsOverlays : public test::EsGlTest {};

TEST_F(EsOverlays, BarycentricEdgesAreDrawnOnTheObjectsOnly) {
    expectEdgesOnTheObjectsOnly();
}

}  // namespace
}  // namespace phonglab
