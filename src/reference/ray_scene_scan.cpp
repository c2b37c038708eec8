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
        instances_.push_back({std::move(mesh), glm::inverse(glm::dmat4(model))});
    }
    void commit() override {}

    std::optional<RayHit> nearest(const glm::vec3& origin,
                                  const glm::vec3& direction) const override {
        std::optional<RayHit> best;
        // In double: for a ray that grazes a turned, scaled triangle (cosine 0.03) float
        // barycentrics are off by up to 3e-4, the ray taken into the mesh's space through a float
        // inverse and the determinant small; the reference should not add that error to Embree's.
        double bestT = 1.0;
        for (std::size_t i = 0; i < instances_.size(); ++i) {
            const Instance& in = instances_[i];
            // An affine map keeps t: the same segment in the mesh's own space.
            const glm::dvec3 o = glm::dvec3(in.toMesh * glm::dvec4(glm::dvec3(origin), 1.0));
            const glm::dvec3 d = glm::dvec3(in.toMesh * glm::dvec4(glm::dvec3(direction), 0.0));
            const Mesh& m = *in.mesh;
            for (std::size_t t = 0; t < m.triangleCount(); ++t) {
                const glm::dvec3 v0(m.vertices[m.indices[t * 3]].position);
                const glm::dvec3 v1(m.vertices[m.indices[t * 3 + 1]].position);
                const glm::dvec3 v2(m.vertices[m.indices[t * 3 + 2]].position);
                const glm::dvec3 e1 = v1 - v0;
                const glm::dvec3 e2 = v2 - v0;
                // Front faces only: the counter-clockwise side's normal faces back at the ray.
                if (!(glm::dot(glm::cross(e1, e2), d) < 0.0)) continue;
                const glm::dvec3 p = glm::cross(d, e2);
                const double det = glm::dot(e1, p);
                if (det == 0.0) continue;
                const double inv = 1.0 / det;
                const glm::dvec3 s = o - v0;
                const double u = glm::dot(s, p) * inv;
                if (u < 0.0 || u > 1.0) continue;
                const glm::dvec3 q = glm::cross(s, e1);
                const double v = glm::dot(d, q) * inv;
                if (v < 0.0 || u + v > 1.0) continue;
                const double hitT = glm::dot(e2, q) * inv;
                if (hitT < 0.0 || hitT > bestT || (best && hitT == bestT)) continue;
                bestT = hitT;
                best = RayHit{static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(t),
                              static_cast<float>(u), static_cast<float>(v)};
            }
        }
        return best;
    }

  private:
    struct Instance {
        std::shared_ptr<const Mesh> mesh;
        glm::dmat4 toMesh;
    };
    std::vector<Instance> instances_;
};

}  // namespace

std::unique_ptr<RayScene> makeScanRayScene() {
    return std::make_unique<ScanRayScene>();
}

}  // namespace phonglab
