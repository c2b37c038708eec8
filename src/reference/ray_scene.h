// RayScene: meshes placed by model matrices, and the nearest front-facing triangle along a ray:
// the CPU reference's ray queries. Embree answers them on the desktop; where Embree is not built
// (the web page) a tree of boxes over each mesh is walked, fast enough for whole images.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "geometry/mesh.h"

namespace phonglab {

struct RayHit {
    std::uint32_t instance = 0;   // in the order they were added
    std::uint32_t primitive = 0;  // the mesh's triangle
    float u = 0.0f;               // the hit is (1 - u - v) v0 + u v1 + v v2
    float v = 0.0f;
};

class RayScene {
  public:
    virtual ~RayScene() = default;
    // An instance of `mesh` (kept alive by the scene) at `model`; numbered from 0 in order.
    virtual void add(std::shared_ptr<const Mesh> mesh, const glm::mat4& model) = 0;
    // After the last add, before the first query.
    virtual void commit() = 0;
    // The nearest triangle on origin + t direction, t in [0, 1], that faces the ray (its
    // counter-clockwise side, in the mesh's own space); back faces are culled as GL culls them.
    virtual std::optional<RayHit> nearest(const glm::vec3& origin,
                                          const glm::vec3& direction) const = 0;
};

// No library (ray_scene_scan.cpp): a tree of boxes over each mesh, the triangles it leaves
// tested in turn; `tree` false tests every triangle (the tests' yardstick). The same hits
// either way, ties included.
std::unique_ptr<RayScene> makeScanRayScene(bool tree = true);
#ifdef PHONGLAB_HAVE_EMBREE
// Embree's BVHs, one a mesh shared by its instances (ray_scene_embree.cpp).
std::unique_ptr<RayScene> makeEmbreeRayScene();
#endif

// Embree where it is built, else the scan.
inline std::unique_ptr<RayScene> makeRayScene() {
#ifdef PHONGLAB_HAVE_EMBREE
    return makeEmbreeRayScene();
#else
    return makeScanRayScene();
#endif
}

}  // namespace phonglab
