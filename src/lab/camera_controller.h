// CameraController: the lab's fly and orbit cameras, as pure math over a Scene's Camera.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "lab/key_codes.h"
#include "scene/scene.h"

namespace phonglab {

enum class CameraMode { Fly, Orbit };

// One frame's camera input, already filtered (nothing here while the panel has the keyboard).
struct CameraInput {
    glm::vec3 move{0.0f};  // x: right(+)/left(-), y: up/down, z: forward(+)/back(-); each -1..1
    bool fast = false;     // Shift
    bool looking = false;  // fly: right button held; orbit: left button dragging
    float lookDx = 0.0f, lookDy = 0.0f;  // cursor pixels this frame
    float scroll = 0.0f;                 // wheel steps this frame
};

// The held keys' part of the camera's input, one table for both faces: W and S forward and back,
// D and A right and left, Space up and Left Ctrl down, either Shift fast. `down(code)` says
// whether a key (lab/key_codes.h) is held.
template <typename IsDown>
void applyHeldKeys(CameraInput& in, IsDown down) {
    auto axis = [&](int plus, int minus) {
        return (down(plus) ? 1.0f : 0.0f) - (down(minus) ? 1.0f : 0.0f);
    };
    in.move = {axis(keycode::kD, keycode::kA), axis(keycode::kSpace, keycode::kLeftControl),
               axis(keycode::kW, keycode::kS)};
    in.fast = down(keycode::kLeftShift) || down(keycode::kRightShift);
}

class CameraController {
  public:
    static constexpr float kSpeed = 2.5f;        // units per second
    static constexpr float kFastFactor = 4.0f;   // with Shift
    static constexpr float kSensitivity = 0.1f;  // degrees per cursor pixel
    static constexpr float kMaxPitch = 89.0f;    // degrees; at 90 lookAt's up vector degenerates
    static constexpr float kMinFov = 1.0f, kMaxFov = 90.0f;
    static constexpr float kMinDistance = 0.2f;  // orbit dolly limits
    static constexpr float kMaxDistance = 1000.0f;
    static constexpr float kMaxCoordinate = 1.0e4f;  // what `render` accepts

    // Starts from the scene's camera, looking where it looks.
    explicit CameraController(const Camera& start);

    CameraMode mode() const { return mode_; }
    // Switching keeps the current view: orbit takes the fly camera's look-at point at the
    // current distance.
    void setMode(CameraMode m);

    // Applies one frame of input over dt seconds. Returns true when the camera moved; only then
    // should camera() be written back, so that an untouched lab shows exactly the scene's view.
    bool update(const CameraInput& in, double dt);

    // The camera to draw with: position, target and fov from the controller, the rest as given.
    Camera camera() const { return camera_; }
    float yawDegrees() const { return yaw_; }
    float pitchDegrees() const { return pitch_; }

    // Sets the field of view as given (a scene may start wider than the wheel's 1..90 range).
    void setFov(float degrees);

    // Resets to another camera (e.g. the chapter's defaults).
    void reset(const Camera& c);

  private:
    glm::vec3 front() const;
    void rebuild();

    CameraMode mode_ = CameraMode::Fly;
    Camera camera_;
    float yaw_ = 0.0f;       // degrees, 0 = +x, 90 = +z
    float pitch_ = 0.0f;     // degrees, positive looks up
    float distance_ = 1.0f;  // orbit radius; also how far ahead the fly target sits
};

// The aspect ratio for a framebuffer, or nothing for a minimised (0-sized) one.
std::optional<float> aspectRatio(int width, int height);

}  // namespace phonglab
