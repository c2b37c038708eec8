// The side view: every direction of a Fibonacci sphere over the normal's side tried, the one
// whose screen shows the arrows' directions farthest apart kept.
#include "reference/side_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

namespace phonglab {

namespace {

// The arrows compared: H is left out, since it lies between N and L by its making.
bool compared(ModelVector v) {
    return v == ModelVector::N || v == ModelVector::L || v == ModelVector::R || v == ModelVector::V;
}

// Clip space to the view's pixels, with the height as the unit (x scaled by the aspect).
std::optional<glm::vec2> onScreen(const glm::mat4& viewProjection, const glm::vec3& p,
                                  float aspect) {
    const glm::vec4 c = viewProjection * glm::vec4(p, 1.0f);
    if (c.w <= 1e-4f) return std::nullopt;
    return glm::vec2(c.x / c.w * aspect, c.y / c.w) * 0.5f;
}

}  // namespace

float smallestScreenAngle(const Camera& camera, const std::vector<LabelledArrow>& arrows,
                          float aspect) {
    const glm::mat4 vp = projectionMatrix(camera, aspect) * viewMatrix(camera);
    std::vector<float> angles;
    for (const LabelledArrow& a : arrows) {
        if (!compared(a.vector)) continue;
        const auto from = onScreen(vp, a.from, aspect);
        const auto tip = onScreen(vp, a.tip, aspect);
        if (!from || !tip) return 0.0f;
        const glm::vec2 d = *tip - *from;
        if (glm::length(d) < 0.1f) return 0.0f;  // seen end on: a dot, not a direction
        angles.push_back(std::atan2(d.y, d.x));
    }
    if (angles.size() < 2) return 0.0f;
    float smallest = 180.0f;
    for (std::size_t i = 0; i < angles.size(); ++i) {
        for (std::size_t j = i + 1; j < angles.size(); ++j) {
            float d = std::abs(angles[i] - angles[j]);
            d = std::min(d, 2.0f * std::numbers::pi_v<float> - d);
            smallest = std::min(smallest, d * 180.0f / std::numbers::pi_v<float>);
        }
    }
    return smallest;
}

Camera sideViewCamera(const Camera& current, const std::vector<LabelledArrow>& arrows,
                      float aspect) {
    if (arrows.empty()) return current;
    glm::vec3 point = arrows.front().from;
    glm::vec3 normal(0.0f, 1.0f, 0.0f);
    for (const LabelledArrow& a : arrows) {
        if (a.vector == ModelVector::N) normal = glm::normalize(a.tip - a.from);
    }
    // The arrows (0.5 long) over about half the view's height.
    const float distance = kArrowLength / std::tan(glm::radians(current.fovDegrees) * 0.5f) * 1.6f;
    Camera best = current;
    float bestAngle = -1.0f;
    constexpr int kDirections = 512;
    const float golden = std::numbers::pi_v<float> * (3.0f - std::sqrt(5.0f));
    for (int i = 0; i < kDirections; ++i) {
        const float y = 1.0f - 2.0f * (static_cast<float>(i) + 0.5f) / kDirections;
        const float r = std::sqrt(1.0f - y * y);
        const glm::vec3 dir(r * std::cos(golden * static_cast<float>(i)), y,
                            r * std::sin(golden * static_cast<float>(i)));
        // On the side the normal points to (the surface never hides the arrows), and not
        // along the up vector (lookAt has no side there).
        if (glm::dot(dir, normal) < 0.2f) continue;
        if (std::abs(glm::dot(dir, glm::normalize(current.up))) > 0.95f) continue;
        Camera c = current;
        c.target = point;
        c.position = point + dir * distance;
        const float angle = smallestScreenAngle(c, arrows, aspect);
        if (angle > bestAngle) {
            bestAngle = angle;
            best = c;
        }
    }
    return best;
}

}  // namespace phonglab
