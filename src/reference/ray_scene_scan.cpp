// Ray queries without a library: the ray taken into each instance's space and tested against
// the triangles a tree of boxes leaves (Moller-Trumbore), the nearest front face kept.
#include "reference/ray_scene.h"

#include <algorithm>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

namespace phonglab {

namespace {

// A binary tree of boxes over one mesh's triangles, in the mesh's own space: a ray tests only
// the triangles whose boxes it passes through (a few dozen of a sphere's thousands).
struct Bvh {
    struct Node {
        glm::dvec3 lo{0.0}, hi{0.0};
        std::uint32_t first = 0, count = 0;  // a leaf: triangles order[first, first + count)
        std::uint32_t right = 0;             // an inner node: the left child follows it
    };
    std::vector<Node> nodes;
    std::vector<std::uint32_t> order;  // triangle indices, grouped by leaf

    explicit Bvh(const Mesh& m) {
        const std::size_t n = m.triangleCount();
        order.resize(n);
        std::vector<glm::dvec3> lo(n), hi(n), centre(n);
        for (std::size_t t = 0; t < n; ++t) {
            order[t] = static_cast<std::uint32_t>(t);
            const glm::dvec3 v0(m.vertices[m.indices[t * 3]].position);
            const glm::dvec3 v1(m.vertices[m.indices[t * 3 + 1]].position);
            const glm::dvec3 v2(m.vertices[m.indices[t * 3 + 2]].position);
            lo[t] = glm::min(v0, glm::min(v1, v2));
            hi[t] = glm::max(v0, glm::max(v1, v2));
            centre[t] = (lo[t] + hi[t]) * 0.5;
        }
        nodes.reserve(2 * n + 1);
        build(0, static_cast<std::uint32_t>(n), lo, hi, centre);
    }

    std::uint32_t build(std::uint32_t first, std::uint32_t count, const std::vector<glm::dvec3>& lo,
                        const std::vector<glm::dvec3>& hi, const std::vector<glm::dvec3>& centre) {
        const auto index = static_cast<std::uint32_t>(nodes.size());
        nodes.emplace_back();
        Node node;
        node.lo = glm::dvec3(std::numeric_limits<double>::infinity());
        node.hi = -node.lo;
        glm::dvec3 clo = node.lo, chi = node.hi;
        for (std::uint32_t k = first; k < first + count; ++k) {
            node.lo = glm::min(node.lo, lo[order[k]]);
            node.hi = glm::max(node.hi, hi[order[k]]);
            clo = glm::min(clo, centre[order[k]]);
            chi = glm::max(chi, centre[order[k]]);
        }
        // A hair wider than the triangles: a ray grazing a box face still reaches the test that
        // decides, the triangle's own.
        const glm::dvec3 pad = (node.hi - node.lo) * 1e-7 + 1e-9;
        node.lo -= pad;
        node.hi += pad;
        constexpr std::uint32_t kLeaf = 4;
        if (count <= kLeaf) {
            node.first = first;
            node.count = count;
            nodes[index] = node;
            return index;
        }
        const glm::dvec3 extent = chi - clo;
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                         : extent.y >= extent.z                       ? 1
                                                                      : 2;
        const std::uint32_t half = count / 2;
        std::nth_element(
            order.begin() + first, order.begin() + first + half, order.begin() + first + count,
            [&](std::uint32_t a, std::uint32_t b) { return centre[a][axis] < centre[b][axis]; });
        nodes[index] = node;
        build(first, half, lo, hi, centre);
        const std::uint32_t right = build(first + half, count - half, lo, hi, centre);
        nodes[index].right = right;
        return index;
    }
};

// Whether o + t d meets the box for some t in [0, tMax].
bool meetsBox(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi,
              double tMax) {
    double t0 = 0.0, t1 = tMax;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < lo[a] || o[a] > hi[a]) return false;
            continue;
        }
        double near = (lo[a] - o[a]) / d[a], far = (hi[a] - o[a]) / d[a];
        if (near > far) std::swap(near, far);
        t0 = std::max(t0, near);
        t1 = std::min(t1, far);
        if (t0 > t1) return false;
    }
    return true;
}

class ScanRayScene final : public RayScene {
  public:
    explicit ScanRayScene(bool tree) : tree_(tree) {}

    void add(std::shared_ptr<const Mesh> mesh, const glm::mat4& model) override {
        instances_.push_back({std::move(mesh), glm::inverse(glm::dmat4(model)), nullptr});
    }
    void commit() override {
        if (!tree_) return;
        for (Instance& in : instances_) {
            auto& tree = trees_[in.mesh.get()];  // one a mesh, shared by its instances
            if (!tree) tree = std::make_unique<Bvh>(*in.mesh);
            in.tree = tree.get();
        }
    }

    std::optional<RayHit> nearest(const glm::vec3& origin,
                                  const glm::vec3& direction) const override {
        Nearest best;
        for (std::size_t i = 0; i < instances_.size(); ++i) {
            const Instance& in = instances_[i];
            // An affine map keeps t: the same segment in the mesh's own space.
            const glm::dvec3 o = glm::dvec3(in.toMesh * glm::dvec4(glm::dvec3(origin), 1.0));
            const glm::dvec3 d = glm::dvec3(in.toMesh * glm::dvec4(glm::dvec3(direction), 0.0));
            const Mesh& m = *in.mesh;
            const auto instance = static_cast<std::uint32_t>(i);
            if (in.tree == nullptr) {
                for (std::size_t t = 0; t < m.triangleCount(); ++t) {
                    test(m, instance, static_cast<std::uint32_t>(t), o, d, best);
                }
                continue;
            }
            std::uint32_t stack[64];
            int top = 0;
            stack[top++] = 0;
            while (top > 0) {
                const Bvh::Node& node = in.tree->nodes[stack[--top]];
                if (!meetsBox(o, d, node.lo, node.hi, best.t)) continue;
                if (node.count > 0) {
                    for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
                        test(m, instance, in.tree->order[k], o, d, best);
                    }
                    continue;
                }
                const auto self = static_cast<std::uint32_t>(&node - in.tree->nodes.data());
                stack[top++] = node.right;
                stack[top++] = self + 1;
            }
        }
        return best.hit;
    }

  private:
    struct Nearest {
        std::optional<RayHit> hit;
        // In double: for a ray that grazes a turned, scaled triangle (cosine 0.03) float
        // barycentrics are off by up to 3e-4, the ray taken into the mesh's space through a float
        // inverse and the determinant small; the reference should not add that error to Embree's.
        double t = 1.0;
    };

    // Moller-Trumbore on one triangle; the nearest kept, a tie going to the earlier instance and
    // triangle (the order a scan of every triangle meets them in, whatever the tree's order).
    static void test(const Mesh& m, std::uint32_t instance, std::uint32_t t, const glm::dvec3& o,
                     const glm::dvec3& d, Nearest& best) {
        const glm::dvec3 v0(m.vertices[m.indices[t * 3]].position);
        const glm::dvec3 v1(m.vertices[m.indices[t * 3 + 1]].position);
        const glm::dvec3 v2(m.vertices[m.indices[t * 3 + 2]].position);
        const glm::dvec3 e1 = v1 - v0;
        const glm::dvec3 e2 = v2 - v0;
        // Front faces only: the counter-clockwise side's normal faces back at the ray.
        if (!(glm::dot(glm::cross(e1, e2), d) < 0.0)) return;
        const glm::dvec3 p = glm::cross(d, e2);
        const double det = glm::dot(e1, p);
        if (det == 0.0) return;
        const double inv = 1.0 / det;
        const glm::dvec3 s = o - v0;
        const double u = glm::dot(s, p) * inv;
        if (u < 0.0 || u > 1.0) return;
        const glm::dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(d, q) * inv;
        if (v < 0.0 || u + v > 1.0) return;
        const double hitT = glm::dot(e2, q) * inv;
        if (hitT < 0.0 || hitT > best.t) return;
        if (best.hit && hitT == best.t &&
            std::pair(best.hit->instance, best.hit->primitive) < std::pair(instance, t)) {
            return;
        }
        best.t = hitT;
        best.hit = RayHit{instance, t, static_cast<float>(u), static_cast<float>(v)};
    }

    struct Instance {
        std::shared_ptr<const Mesh> mesh;
        glm::dmat4 toMesh;
        const Bvh* tree;  // null: every triangle tested
    };
    bool tree_;
    std::vector<Instance> instances_;
    std::map<const Mesh*, std::unique_ptr<Bvh>> trees_;
};

}  // namespace

std::unique_ptr<RayScene> makeScanRayScene(bool tree) {
    return std::make_unique<ScanRayScene>(tree);
}

}  // namespace phonglab
