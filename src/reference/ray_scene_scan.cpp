// Ray queries without a library: the ray taken into each instance's space and tested against
// every triangle (Moller-Trumbore), the nearest front face kept.
#include "reference/ray_scene.h"

#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

namespace phonglab {

namespace {

class ScanRayScene final : public RayScene {
  public:
    void add(std::shared_ptr<const Mesh> mesh, const glm::mat4& model) override {
        instances_.push_back({std::move(mesh), glm::inverse(model)});
    }
    void commit() override {}

    std::optional<RayHit> nearest(const glm::vec3& origin,
                                  const glm::vec3& direction) const override {
        std::optional<RayHit> best;
        float bestT = 1.0f;
        for (std::size_t i = 0; i < instances_.size(); ++i) {
            const Instance& in = instances_[i];
            // An affine map keeps t: the same segment in the mesh's own space.
            const glm::vec3 o = glm::vec3(in.toMesh * glm::vec4(origin, 1.0f));
            const glm::vec3 d = glm::vec3(in.toMesh * glm::vec4(direction, 0.0f));
            const Mesh& m = *in.mesh;
            for (std::size_t t = 0; t < m.triangleCount(); ++t) {
                const glm::vec3& v0 = m.vertices[m.indices[t * 3]].position;
                const glm::vec3& v1 = m.vertices[m.indices[t * 3 + 1]].position;
                const glm::vec3& v2 = m.vertices[m.indices[t * 3 + 2]].position;
                const glm::vec3 e1 = v1 - v0;
                const glm::vec3 e2 = v2 - v0;
                // Front faces only: the counter-clockwise side's normal faces back at the ray.
                if (!(glm::dot(glm::cross(e1, e2), d) < 0.0f)) continue;
                const glm::vec3 p = glm::cross(d, e2);
                const float det = glm::dot(e1, p);
                if (det == 0.0f) continue;
                const float inv = 1.0f / det;
                const glm::vec3 s = o - v0;
                const float u = glm::dot(s, p) * inv;
                if (u < 0.0f || u > 1.0f) continue;
                const glm::vec3 q = glm::cross(s, e1);
                const float v = glm::dot(d, q) * inv;
                if (v < 0.0f || u + v > 1.0f) continue;
                const float hitT = glm::dot(e2, q) * inv;
                if (hitT < 0.0f || hitT > bestT || (best && hitT == bestT)) continue;
                bestT = hitT;
                best = RayHit{static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(t), u, v};
            }
        }
        return best;
    }

  private:
    struct Instance {
        std::shared_ptr<const Mesh> mesh;
        glm::mat4 toMesh;
    };
    std::vector<Instance> instances_;
};

}  // namespace

std::unique_ptr<RayScene> makeScanRayScene() {
    return std::make_unique<ScanRayScene>();
}

}  // namespace phonglab
