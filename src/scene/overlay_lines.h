// Lines drawn over the scene: exercise 1's light path, the inspected point's vectors.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace phonglab {

struct OverlayLine {
    glm::vec3 a{0.0f};  // world space
    glm::vec3 b{0.0f};
    glm::vec3 color{1.0f};
};

struct OverlayLines {
    std::vector<OverlayLine> depthTested;  // hidden behind the objects, like the path
    std::vector<OverlayLine> onTop;        // always seen, like the arrows at a point
    bool empty() const { return depthTested.empty() && onTop.empty(); }
};

// Exercise 1's path of light 0, (1 + 2 sin T, sin(T / 2), z) over one period (4 pi), as a
// closed polyline of `segments` lines in the light's colour; none for a directional light.
std::vector<OverlayLine> lightPathLines(const Scene& scene, int segments = 192);

// An arrow from `from` along `direction` (any length), `length` long, with a small head.
void addArrow(std::vector<OverlayLine>& out, const glm::vec3& from, const glm::vec3& direction,
              float length, const glm::vec3& color);

}  // namespace phonglab
