// The path's polyline and the arrows' lines.
#include "scene/overlay_lines.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "lighting/light_animation.h"

namespace phonglab {

std::vector<OverlayLine> lightPathLines(const Scene& scene, int segments) {
    std::vector<OverlayLine> out;
    const Light& l = scene.lights[0];
    if (!hasPosition(l.kind)) return out;
    constexpr double kPeriod = 4.0 * 3.14159265358979323846;
    glm::vec3 previous = animatedLightPosition(0.0, l.position.z);
    for (int i = 1; i <= segments; ++i) {
        const glm::vec3 p = animatedLightPosition(kPeriod * i / segments, l.position.z);
        out.push_back({previous, p, l.color});
        previous = p;
    }
    return out;
}

void addArrow(std::vector<OverlayLine>& out, const glm::vec3& from, const glm::vec3& direction,
              float length, const glm::vec3& color) {
    if (!(glm::length(direction) > 0.0f)) return;
    const glm::vec3 d = glm::normalize(direction);
    const glm::vec3 tip = from + d * length;
    out.push_back({from, tip, color});
    // Two barbs in a plane containing the shaft, a fifth of its length.
    const glm::vec3 helper = std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 side = glm::normalize(glm::cross(d, helper));
    const float barb = length * 0.2f;
    out.push_back({tip, tip - d * barb + side * (barb * 0.5f), color});
    out.push_back({tip, tip - d * barb - side * (barb * 0.5f), color});
}

}  // namespace phonglab
