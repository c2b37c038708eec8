// The view frustum as six planes, and whether a bounding sphere can be seen through it.
#pragma once

#include <array>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace phonglab {

// Planes (xyz: unit inward normal, w: offset) of clip space -w <= x, y, z <= w, taken from the
// rows of projection * view (Gribb and Hartmann), in world space.
class Frustum {
  public:
    explicit Frustum(const glm::mat4& viewProjection) {
        const auto row = [&](int i) {
            return glm::vec4(viewProjection[0][i], viewProjection[1][i], viewProjection[2][i],
                             viewProjection[3][i]);
        };
        const glm::vec4 w = row(3);
        planes_ = {w + row(0), w - row(0), w + row(1), w - row(1), w + row(2), w - row(2)};
        for (glm::vec4& p : planes_) p /= glm::length(glm::vec3(p));
    }

    // False only when the sphere lies wholly outside one plane: a sphere near a corner of the
    // frustum may be kept though it is not seen, never the other way round.
    bool maySee(const glm::vec3& centre, float radius) const {
        for (const glm::vec4& p : planes_) {
            if (glm::dot(glm::vec3(p), centre) + p.w < -radius) return false;
        }
        return true;
    }

  private:
    std::array<glm::vec4, 6> planes_;
};

}  // namespace phonglab
