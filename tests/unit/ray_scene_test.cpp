// The two ray query backends agree: the scan the web page uses finds the triangle Embree finds.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/mesh.h"
#include "geometry/mesh_spec.h"
#include "reference/ray_scene.h"

namespace phonglab {
namespace {

TEST(RayScene, TheScanFindsWhatEmbreeFinds) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    // Braces: the draws in order, so every compiler makes the same scene and rays (in a call's
    // parentheses the order is unspecified, and GCC and clang differ).
    const auto embree = makeEmbreeRayScene();
    const auto scan = makeScanRayScene();
    std::vector<std::shared_ptr<const Mesh>> meshes;
    std::vector<glm::mat4> models;
    // Cubes and spheres, turned, scaled (one mirrored) and spread out.
    for (int i = 0; i < 6; ++i) {
        const auto mesh = builtInMesh(meshSpecOf(i % 2 == 0 ? "cube" : "sphere"));
        const glm::vec3 at{unit(rng), unit(rng), unit(rng)};
        glm::mat4 model = glm::translate(glm::mat4(1.0f), at * 1.5f);
        const glm::vec3 axis = glm::normalize(glm::vec3{1.0f, unit(rng), 0.5f});
        model = glm::rotate(model, unit(rng) * 3.0f, axis);
        model = glm::scale(model, glm::vec3(0.6f + 0.3f * unit(rng), 0.7f, i == 3 ? -0.8f : 0.9f));
        embree->add(mesh, model);
        scan->add(mesh, model);
        meshes.push_back(mesh);
        models.push_back(model);
    }
    embree->commit();
    scan->commit();
    int hits = 0, same = 0, grazing = 0;
    for (int r = 0; r < 4000; ++r) {
        const glm::vec3 from = glm::normalize(glm::vec3{unit(rng), unit(rng), unit(rng)}) * 6.0f;
        const glm::vec3 to{unit(rng) * 2.0f, unit(rng) * 2.0f, unit(rng) * 2.0f};
        const auto a = embree->nearest(from, (to - from) * 1.5f);
        const auto b = scan->nearest(from, (to - from) * 1.5f);
        ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << r;
        if (!a) continue;
        ++hits;
        if (a->instance == b->instance && a->primitive == b->primitive) {
            ++same;
            // How squarely the ray meets the triangle: barycentrics in float are as good as
            // that angle allows, in any implementation (a ray at cosine c moves them by about
            // 1/c times a square hit's error). 1e-4 down to cosine 0.1 (84 degrees from the
            // normal), and in proportion beyond: ray 950 here, at cosine 0.03, has Embree's v
            // 2.6e-4 from the scan's (which computes in double).
            const Mesh& m = *meshes[a->instance];
            const glm::mat4& model = models[a->instance];
            glm::vec3 p[3];
            for (int k = 0; k < 3; ++k) {
                const glm::vec3& at = m.vertices[m.indices[a->primitive * 3 + k]].position;
                p[k] = glm::vec3(model * glm::vec4(at, 1.0f));
            }
            const glm::vec3 normal = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
            const float cosine = std::abs(glm::dot(normal, glm::normalize(to - from)));
            grazing += cosine < 0.1f;
            const float tolerance = 1e-4f * std::max(1.0f, 0.1f / cosine);
            EXPECT_NEAR(a->u, b->u, tolerance) << "ray " << r << " at cosine " << cosine;
            EXPECT_NEAR(a->v, b->v, tolerance) << "ray " << r << " at cosine " << cosine;
        }
    }
    EXPECT_GT(hits, 500);  // a good part of the rays meet something: not a vacuous comparison
    EXPECT_LT(grazing, hits / 10);  // and most are held to 1e-4
    // Rays through a shared edge may take either triangle; no more than a few do.
    EXPECT_GE(same, hits - 4);
}

// The tree of boxes changes which triangles are tested, never the answer: the same triangle,
// the same barycentrics and the same tie-breaks as testing every triangle, on rays aimed at the
// objects (most of them hit, many near edges) over cubes, spheres and tori.
TEST(RayScene, TheTreeFindsExactlyWhatTestingEveryTriangleFinds) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const auto tree = makeScanRayScene(true);
    const auto all = makeScanRayScene(false);
    const char* shapes[] = {"cube", "sphere", "torus", "sphere:7"};
    for (int i = 0; i < 8; ++i) {
        const auto mesh = builtInMesh(meshSpecOf(shapes[i % 4]));
        const glm::vec3 at{unit(rng), unit(rng), unit(rng)};
        glm::mat4 model = glm::translate(glm::mat4(1.0f), at * 1.5f);
        const glm::vec3 axis = glm::normalize(glm::vec3{1.0f, unit(rng), 0.5f});
        model = glm::rotate(model, unit(rng) * 3.0f, axis);
        model = glm::scale(model, glm::vec3(0.6f + 0.3f * unit(rng), 0.7f, i == 5 ? -0.8f : 0.9f));
        tree->add(mesh, model);
        all->add(mesh, model);
    }
    tree->commit();
    all->commit();
    int hits = 0;
    for (int r = 0; r < 6000; ++r) {
        const glm::vec3 from = glm::normalize(glm::vec3{unit(rng), unit(rng), unit(rng)}) * 6.0f;
        const glm::vec3 to{unit(rng) * 1.5f, unit(rng) * 1.5f, unit(rng) * 1.5f};
        const auto a = tree->nearest(from, (to - from) * 1.5f);
        const auto b = all->nearest(from, (to - from) * 1.5f);
        ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << r;
        if (!a) continue;
        ++hits;
        EXPECT_EQ(a->instance, b->instance) << "ray " << r;
        EXPECT_EQ(a->primitive, b->primitive) << "ray " << r;
        EXPECT_EQ(a->u, b->u) << "ray " << r;
        EXPECT_EQ(a->v, b->v) << "ray " << r;
    }
    EXPECT_GT(hits, 1000);  // not a comparison of misses (1529 of the 6000 hit)
}

TEST(RayScene, BackFacesAreNotHit) {
    const auto scan = makeScanRayScene();
    const auto cube = builtInMesh(MeshSpec{});
    scan->add(cube, glm::mat4(1.0f));
    scan->commit();
    // From outside the cube, through it: the near face (z = 0.5, normal +z), not the far one.
    const auto in = scan->nearest({0.1f, 0.2f, 3.0f}, {0.0f, 0.0f, -6.0f});
    ASSERT_TRUE(in);
    EXPECT_EQ(cube->vertices[cube->indices[in->primitive * 3]].normal, glm::vec3(0, 0, 1));
    // From inside, every face is a back face: no hit.
    EXPECT_FALSE(scan->nearest({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 3.0f}));
}

}  // namespace
}  // namespace phonglab
