// The two ray query backends agree: the scan the web page uses finds the triangle Embree finds.
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/mesh_spec.h"
#include "reference/ray_scene.h"

namespace phonglab {
namespace {

TEST(RayScene, TheScanFindsWhatEmbreeFinds) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const auto embree = makeEmbreeRayScene();
    const auto scan = makeScanRayScene();
    // Cubes and spheres, turned, scaled (one mirrored) and spread out.
    for (int i = 0; i < 6; ++i) {
        const auto mesh = builtInMesh(meshSpecOf(i % 2 == 0 ? "cube" : "sphere"));
        const glm::vec3 at(unit(rng), unit(rng), unit(rng));
        glm::mat4 model = glm::translate(glm::mat4(1.0f), at * 1.5f);
        const glm::vec3 axis = glm::normalize(glm::vec3(1.0f, unit(rng), 0.5f));
        model = glm::rotate(model, unit(rng) * 3.0f, axis);
        model = glm::scale(model, glm::vec3(0.6f + 0.3f * unit(rng), 0.7f, i == 3 ? -0.8f : 0.9f));
        embree->add(mesh, model);
        scan->add(mesh, model);
    }
    embree->commit();
    scan->commit();
    int hits = 0, same = 0;
    for (int r = 0; r < 4000; ++r) {
        const glm::vec3 from = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng))) * 6.0f;
        const glm::vec3 to(unit(rng) * 2.0f, unit(rng) * 2.0f, unit(rng) * 2.0f);
        const auto a = embree->nearest(from, (to - from) * 1.5f);
        const auto b = scan->nearest(from, (to - from) * 1.5f);
        ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << r;
        if (!a) continue;
        ++hits;
        if (a->instance == b->instance && a->primitive == b->primitive) {
            ++same;
            EXPECT_NEAR(a->u, b->u, 1e-4f);
            EXPECT_NEAR(a->v, b->v, 1e-4f);
        }
    }
    EXPECT_GT(hits, 500);  // a good part of the rays meet something: not a vacuous comparison
    // Rays through a shared edge may take either triangle; no more than a few do.
    EXPECT_GE(same, hits - 4);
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
