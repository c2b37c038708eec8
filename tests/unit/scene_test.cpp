// The matrices a Scene implies and exercise 1's light path, against values worked out by hand.
#include <cmath>
#include <map>
#include <tuple>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "geometry/sphere.h"
#include "lighting/light_animation.h"
#include "scene/lighting_frame.h"
#include "scene/scene.h"

namespace phonglab {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expectNear(const glm::vec3& a, const glm::vec3& b, float tol = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) {
    const glm::vec4 q = m * glm::vec4(p, 1.0f);
    return glm::vec3(q) / q.w;
}

TEST(LightPath, IsOnePlusTwoSinTAndSinHalfT) {
    expectNear(animatedLightPosition(0.0, 2.0f), {1.0f, 0.0f, 2.0f});
    expectNear(animatedLightPosition(kPi / 2, 7.0f),
               {3.0f, static_cast<float>(std::sin(kPi / 4)), 7.0f});
    expectNear(animatedLightPosition(kPi, -1.0f), {1.0f, 1.0f, -1.0f});
    expectNear(animatedLightPosition(3 * kPi / 2, 0.0f),
               {-1.0f, static_cast<float>(std::sin(3 * kPi / 4)), 0.0f});
    Scene s;
    EXPECT_EQ(effectiveLightPosition(s, 0), s.lights[0].position);  // no time: the static light
    s.time = kPi / 2;
    expectNear(effectiveLightPosition(s, 0), {3.0f, static_cast<float>(std::sin(kPi / 4)), 2.0f});
}

TEST(SceneMatrices, ModelIsTranslateRotateScaleAppliedRightToLeft) {
    Object t;
    t.translate = {1.0f, 2.0f, 3.0f};
    t.rotate.degrees = 90.0f;
    t.rotate.axis = {0.0f, 0.0f, 5.0f};  // any length: it is normalized
    t.scale = {2.0f, 1.0f, 1.0f};
    // Scale first: (1,0,0) -> (2,0,0); rotate 90 about z -> (0,2,0); translate -> (1,4,3).
    expectNear(apply(modelMatrix(t), {1.0f, 0.0f, 0.0f}), {1.0f, 4.0f, 3.0f});
    // (0,1,0): scale keeps it, the rotation takes it to (-1,0,0), then (0,2,3).
    expectNear(apply(modelMatrix(t), {0.0f, 1.0f, 0.0f}), {0.0f, 2.0f, 3.0f});
}

TEST(SceneMatrices, ViewPutsTheCameraAtTheOriginLookingDownMinusZ) {
    Camera c;  // the chapter's default
    const glm::mat4 v = viewMatrix(c);
    expectNear(apply(v, c.position), {0.0f, 0.0f, 0.0f}, 1e-5f);
    const glm::vec3 target = apply(v, c.target);
    EXPECT_NEAR(target.x, 0.0f, 1e-5f);
    EXPECT_NEAR(target.y, 0.0f, 1e-5f);
    EXPECT_NEAR(target.z, -glm::length(c.target - c.position), 1e-5f);
}

TEST(SceneMatrices, ProjectionMapsNearAndFarAndTheFieldOfView) {
    Camera c;
    c.fovDegrees = 90.0f;
    const glm::mat4 p = projectionMatrix(c, 2.0f);
    EXPECT_NEAR(apply(p, {0.0f, 0.0f, -c.nearPlane}).z, -1.0f, 1e-5f);
    EXPECT_NEAR(apply(p, {0.0f, 0.0f, -c.farPlane}).z, 1.0f, 1e-4f);
    // fov 90: at distance d the view spans y in [-d, d], and x in [-2d, 2d] with aspect 2.
    expectNear(apply(p, {4.0f, 2.0f, -2.0f}), {1.0f, 1.0f, apply(p, {0, 0, -2.0f}).z});
}

TEST(LightingFrame, ViewSpaceMovesTheViewerToTheOriginAndTheLightWithIt) {
    Scene s;
    s.objects[0].scale = {0.6f, 1.4f, 1.6f};
    const LightingFrame world = lightingFrame(s);
    expectNear(world.viewPos, s.camera.position);
    expectNear(world.lights[0].position, s.lights[0].position);
    s.shading.space = LightingSpace::View;
    const LightingFrame view = lightingFrame(s);
    expectNear(view.viewPos, {0.0f, 0.0f, 0.0f});
    expectNear(view.lights[0].position, apply(view.view, s.lights[0].position));
    // The light's distance to any point is the same in both spaces (the view is rigid).
    const glm::vec3 p{0.5f, 0.5f, 0.5f};
    EXPECT_NEAR(glm::length(world.lights[0].position - apply(world.objects[0].toLighting, p)),
                glm::length(view.lights[0].position - apply(view.objects[0].toLighting, p)), 1e-5f);
    s.shading.normalMatrix = false;
    const LightingFrame plain = lightingFrame(s);
    EXPECT_EQ(plain.objects[0].normalMatrix, glm::mat3(plain.objects[0].toLighting));
}

TEST(LightingFrame, EveryObjectHasItsMaterialAndEveryPositionedLightACube) {
    Scene s;
    MaterialSpec second;
    second.color = {0.2f, 0.4f, 0.6f};
    second.ambient = 0.1f;
    second.diffuse = 0.2f;
    second.specular = 0.3f;
    second.shininess = 8.0f;
    s.materials.push_back(second);
    s.objects.push_back(Object{});
    s.objects[1].material = 1;
    s.objects[1].translate = {2.0f, 0.0f, 0.0f};
    s.lights.push_back(Light{});
    s.lights[1].kind = LightKind::Directional;
    s.lights.push_back(Light{});
    s.lights[2].kind = LightKind::Spot;
    s.lights[2].cutoffDegrees = {0.0f, 60.0f};
    const LightingFrame f = lightingFrame(s);
    ASSERT_EQ(f.objects.size(), 2u);
    EXPECT_EQ(f.objects[1].material, resolveMaterial(s.materials[1]));
    EXPECT_EQ(f.objects[1].material.color, second.color);
    EXPECT_EQ(f.objects[1].material.specular, 0.3f);
    EXPECT_EQ(f.objects[1].model[3], glm::vec4(2.0f, 0.0f, 0.0f, 1.0f));
    ASSERT_EQ(f.lightCubes.size(), 2u);  // not the directional light
    EXPECT_EQ(f.lightCubes[1].light, 2u);
    EXPECT_NEAR(f.lights[2].cosInner, 1.0f, 1e-7f);
    EXPECT_NEAR(f.lights[2].cosOuter, 0.5f, 1e-6f);
    s.lightCubes = false;
    EXPECT_TRUE(lightingFrame(s).lightCubes.empty());
}

TEST(Sphere, IsWatertightEveryEdgeHasItsReverseTwin) {
    const auto v = sphereVertices();
    using Key = std::tuple<float, float, float>;
    auto key = [](const glm::vec3& p) { return Key{p.x, p.y, p.z}; };
    std::map<std::pair<Key, Key>, int> edges;
    for (std::size_t t = 0; t < v.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
            ++edges[{key(v[t + k].position), key(v[t + (k + 1) % 3].position)}];
        }
    }
    for (const auto& [edge, count] : edges) {
        ASSERT_EQ(count, 1) << "an edge used twice in the same direction";
        const auto twin = edges.find({edge.second, edge.first});
        ASSERT_NE(twin, edges.end()) << "an open edge: the mesh has a hole";
    }
}

TEST(Sphere, IsClosedSmoothAndWoundOutwards) {
    const auto v = sphereVertices();
    EXPECT_EQ(v.size(), 2880u);
    EXPECT_EQ(countClockwiseTriangles(v), 0);
    // The winding is outward by construction, not only after rewinding.
    EXPECT_EQ(countClockwiseTriangles(makeUvSphere(32, 16)), 0);
    for (const Vertex& x : v) {
        ASSERT_NEAR(glm::length(x.normal), 1.0f, 1e-5f);
        ASSERT_NEAR(glm::length(x.position - 0.5f * x.normal), 0.0f, 1e-6f);
    }
    for (std::size_t t = 0; t < v.size(); t += 3) {
        const glm::vec3 n =
            glm::cross(v[t + 1].position - v[t].position, v[t + 2].position - v[t].position);
        ASSERT_GT(glm::length(n), 1e-6f) << "degenerate triangle " << t / 3;
    }
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

Scene gridScene(glm::ivec3 grid, float spacing = 2.0f) {
    Scene s;
    s.grid = grid;
    s.spacing = spacing;
    s.objects[0].translate = {10, 0, 0};
    return s;
}

TEST(Grid, CopiesAreCentredOnObjectZeroAndSpacingApart) {
    const Scene s = gridScene({3, 2, 1}, 1.5f);
    ASSERT_EQ(frameObjectCount(s), 6u);
    glm::vec3 sum(0.0f);
    for (std::size_t k = 0; k < 6; ++k) sum += glm::vec3(gridCopy(s, k).model[3]);
    EXPECT_NEAR(glm::length(sum / 6.0f - glm::vec3(10, 0, 0)), 0.0f, 1e-5f);
    // x varies fastest: copies 0 and 1 are neighbours along x, 0 and 3 along y.
    const glm::vec3 p0(gridCopy(s, 0).model[3]), p1(gridCopy(s, 1).model[3]),
        p3(gridCopy(s, 3).model[3]);
    EXPECT_NEAR(glm::length(p1 - p0 - glm::vec3(1.5f, 0, 0)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(p3 - p0 - glm::vec3(0, 1.5f, 0)), 0.0f, 1e-5f);
}

TEST(Grid, EachCopyIsTurnedAndTintedItsOwnWayAndTheSameEveryTime) {
    const Scene s = gridScene({4, 4, 4});
    for (std::size_t k = 0; k < 64; ++k) {
        const GridCopy a = gridCopy(s, k), b = gridCopy(s, k);
        EXPECT_EQ(a.model, b.model);
        EXPECT_EQ(a.material, b.material);
        // A rotation: orthonormal, no scale, no mirror (object 0's scale is 1).
        EXPECT_NEAR(glm::determinant(glm::mat3(a.model)), 1.0f, 1e-5f);
        // The tint stays within [0.55, 1] of the material's colour.
        const glm::vec3 ratio = a.material.color / s.materials[0].color;
        EXPECT_GE(std::min({ratio.x, ratio.y, ratio.z}), 0.55f - 1e-6f);
        EXPECT_LE(std::max({ratio.x, ratio.y, ratio.z}), 1.0f + 1e-6f);
    }
    EXPECT_NE(glm::mat3(gridCopy(s, 0).model), glm::mat3(gridCopy(s, 1).model));
    EXPECT_NE(gridCopy(s, 0).material.color, gridCopy(s, 1).material.color);
}

TEST(Grid, CopiesTakeTheMaterialsInTurn) {
    Scene s = gridScene({4, 1, 1});
    s.materials.resize(2);
    s.materials[1].shininess = 128.0f;
    EXPECT_EQ(gridCopy(s, 0).material.shininess, 32.0f);
    EXPECT_EQ(gridCopy(s, 1).material.shininess, 128.0f);
    EXPECT_EQ(gridCopy(s, 2).material.shininess, 32.0f);
}

TEST(Grid, WithoutOneObjectZeroIsUnchanged) {
    Scene s;
    s.objects[0].rotate = {30, {0, 1, 0}};
    const LightingFrame f = lightingFrame(s);
    ASSERT_EQ(f.objects.size(), 1u);
    EXPECT_EQ(f.objects[0].model, modelMatrix(s.objects[0]));
    EXPECT_EQ(f.objects[0].material, resolveMaterial(s.materials[0]));
}

TEST(LightingFrame, ExpandsTheGridAndNamesEachMeshOnce) {
    Scene s = gridScene({5, 4, 3});
    Object sphere;
    sphere.mesh.shape = MeshShape::Sphere;
    s.objects.push_back(sphere);
    s.objects.push_back(Object{});  // a second cube, the grid's mesh
    const LightingFrame f = lightingFrame(s);
    ASSERT_EQ(f.objects.size(), 62u);
    ASSERT_EQ(f.meshes.size(), 2u);
    EXPECT_EQ(f.objects[0].mesh, f.objects[61].mesh);
    EXPECT_EQ(f.meshes[f.objects[60].mesh].shape, MeshShape::Sphere);
    EXPECT_EQ(f.objects[60].index, 1u);
    EXPECT_EQ(f.objects[59].index, 0u);
    EXPECT_EQ(f.objects[59].copy, 59u);
    for (std::size_t i = 0; i < f.objects.size(); ++i) {
        EXPECT_EQ(frameObjectModel(s, i), f.objects[i].model) << i;
    }
}

TEST(LightingFrame, RefillingAFrameGivesWhatAFreshOneGives) {
    Scene s = gridScene({3, 3, 3});
    LightingFrame kept;
    lightingFrameInto(s, kept);
    s.grid = {2, 1, 1};
    s.camera.position.x += 1.0f;
    lightingFrameInto(s, kept);
    const LightingFrame fresh = lightingFrame(s);
    ASSERT_EQ(kept.objects.size(), fresh.objects.size());
    for (std::size_t i = 0; i < fresh.objects.size(); ++i) {
        EXPECT_EQ(kept.objects[i].toLighting, fresh.objects[i].toLighting);
    }
    EXPECT_EQ(kept.meshes, fresh.meshes);
    EXPECT_EQ(kept.view, fresh.view);
}

}  // namespace
}  // namespace phonglab
