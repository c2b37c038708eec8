// Fly and orbit camera math.
#include "lab/camera_controller.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace phonglab {

CameraController::CameraController(const Camera& start) {
    reset(start);
}

void CameraController::reset(const Camera& c) {
    camera_ = c;
    const glm::vec3 d = c.target - c.position;
    distance_ = std::max(glm::length(d), kMinDistance);
    const glm::vec3 f = glm::normalize(d);
    yaw_ = glm::degrees(std::atan2(f.z, f.x));
    pitch_ =
        std::clamp(glm::degrees(std::asin(std::clamp(f.y, -1.0f, 1.0f))), -kMaxPitch, kMaxPitch);
}

glm::vec3 CameraController::front() const {
    const float y = glm::radians(yaw_);
    const float p = glm::radians(pitch_);
    return {std::cos(y) * std::cos(p), std::sin(p), std::sin(y) * std::cos(p)};
}

void CameraController::rebuild() {
    if (mode_ == CameraMode::Fly) {
        camera_.target = camera_.position + front() * distance_;
    } else {
        camera_.position = camera_.target - front() * distance_;
    }
}

void CameraController::setFov(float degrees) {
    camera_.fovDegrees = degrees;
}

void CameraController::setMode(CameraMode m) {
    if (m == mode_) return;
    mode_ = m;
    rebuild();
}

bool CameraController::update(const CameraInput& in, double dt) {
    bool moved = false;
    if (in.looking && (in.lookDx != 0.0f || in.lookDy != 0.0f)) {
        // Screen y grows downwards: moving the mouse up looks up (fly) or lifts the eye (orbit).
        yaw_ += in.lookDx * kSensitivity;
        pitch_ = std::clamp(pitch_ - in.lookDy * kSensitivity, -kMaxPitch, kMaxPitch);
        moved = true;
    }
    if (in.scroll != 0.0f) {
        if (mode_ == CameraMode::Fly) {
            camera_.fovDegrees = std::clamp(camera_.fovDegrees - in.scroll, kMinFov, kMaxFov);
        } else {
            distance_ =
                std::clamp(distance_ * std::pow(0.9f, in.scroll), kMinDistance, kMaxDistance);
        }
        moved = true;
    }
    if (mode_ == CameraMode::Fly && in.move != glm::vec3(0.0f) && dt > 0.0) {
        const glm::vec3 f = front();
        const glm::vec3 right = glm::normalize(glm::cross(f, camera_.up));
        const float step = static_cast<float>(dt) * kSpeed * (in.fast ? kFastFactor : 1.0f);
        camera_.position += (right * in.move.x + camera_.up * in.move.y + f * in.move.z) * step;
        // `render` takes coordinates within +-1e4; the copied command must stay valid.
        camera_.position =
            glm::clamp(camera_.position, glm::vec3(-kMaxCoordinate), glm::vec3(kMaxCoordinate));
        moved = true;
    }
    if (moved) rebuild();
    return moved;
}

std::optional<float> aspectRatio(int width, int height) {
    if (width <= 0 || height <= 0) return std::nullopt;
    return static_cast<float>(width) / static_cast<float>(height);
}

}  // namespace phonglab
