// The lab's camera: frame-rate independent movement, pitch clamp, zoom limits, resize aspect.
#include <algorithm>
#include <initializer_list>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "lab/camera_controller.h"

namespace phonglab {
namespace {

Camera lookingDownMinusZ() {
    Camera c;
    c.position = {0.0f, 0.0f, 5.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    return c;
}

TEST(CameraController, StartsLookingWhereTheSceneLooks) {
    const Camera c;  // the chapter's default camera
    CameraController cam(c);
    const glm::vec3 expected = glm::normalize(c.target - c.position);
    const Camera out = cam.camera();
    EXPECT_EQ(out.position, c.position);
    EXPECT_EQ(out.target, c.target) << "untouched, the scene's target is kept exactly";
    CameraInput in;
    in.looking = true;
    in.lookDx = 0.0f;
    EXPECT_FALSE(cam.update(in, 0.016)) << "no input, no change";
    in.lookDx = 1.0f;
    in.lookDx = -1.0f;  // a tiny turn, then the direction is rebuilt from yaw and pitch
    ASSERT_TRUE(cam.update(in, 0.016));
    const glm::vec3 dir = glm::normalize(cam.camera().target - cam.camera().position);
    EXPECT_GT(glm::dot(dir, expected), 0.999f);
}

TEST(CameraController, MovementDependsOnTimeNotOnFrameRate) {
    CameraInput forward;
    forward.move = {0.0f, 0.0f, 1.0f};
    CameraController at30(lookingDownMinusZ());
    CameraController at240(lookingDownMinusZ());
    for (int i = 0; i < 30; ++i) at30.update(forward, 1.0 / 30.0);
    for (int i = 0; i < 240; ++i) at240.update(forward, 1.0 / 240.0);
    EXPECT_NEAR(at30.camera().position.z, 5.0f - CameraController::kSpeed, 1e-3f);
    EXPECT_NEAR(at240.camera().position.z, at30.camera().position.z, 1e-3f);
    // Shift: four times as far in the same time.
    CameraController fast(lookingDownMinusZ());
    forward.fast = true;
    fast.update(forward, 0.5);
    EXPECT_NEAR(fast.camera().position.z, 5.0f - 0.5f * 4.0f * CameraController::kSpeed, 1e-3f);
}

TEST(CameraController, StrafeAndRiseAreRightAndUp) {
    CameraController cam(lookingDownMinusZ());
    CameraInput in;
    in.move = {1.0f, 1.0f, 0.0f};
    cam.update(in, 1.0);
    EXPECT_NEAR(cam.camera().position.x, CameraController::kSpeed, 1e-4f);  // right of -z is +x
    EXPECT_NEAR(cam.camera().position.y, CameraController::kSpeed, 1e-4f);
}

TEST(CameraController, PitchIsClampedShortOfStraightUpOrDown) {
    CameraController cam(lookingDownMinusZ());
    CameraInput in;
    in.looking = true;
    in.lookDy = -100000.0f;  // mouse far up
    cam.update(in, 0.016);
    EXPECT_FLOAT_EQ(cam.pitchDegrees(), CameraController::kMaxPitch);
    in.lookDy = 100000.0f;
    cam.update(in, 0.016);
    EXPECT_FLOAT_EQ(cam.pitchDegrees(), -CameraController::kMaxPitch);
    const Camera c = cam.camera();
    EXPECT_GT(glm::length(glm::cross(glm::normalize(c.target - c.position), c.up)), 0.01f);
}

TEST(CameraController, LookingNeedsTheButton) {
    CameraController cam(lookingDownMinusZ());
    CameraInput in;
    in.lookDx = 50.0f;  // cursor moved, button up
    EXPECT_FALSE(cam.update(in, 0.016));
}

TEST(CameraController, ScrollZoomsBetweenOneAndNinetyDegrees) {
    CameraController cam(lookingDownMinusZ());
    CameraInput in;
    in.scroll = 1000.0f;
    cam.update(in, 0.016);
    EXPECT_FLOAT_EQ(cam.camera().fovDegrees, 1.0f);
    in.scroll = -1000.0f;
    cam.update(in, 0.016);
    EXPECT_FLOAT_EQ(cam.camera().fovDegrees, 90.0f);
}

TEST(CameraController, OrbitKeepsTheTargetAndDistance) {
    CameraController cam(lookingDownMinusZ());
    cam.setMode(CameraMode::Orbit);
    CameraInput drag;
    drag.looking = true;
    drag.lookDx = 300.0f;  // 30 degrees around
    cam.update(drag, 0.016);
    const Camera c = cam.camera();
    EXPECT_NEAR(glm::length(c.target), 0.0f, 1e-4f);
    EXPECT_NEAR(glm::length(c.position - c.target), 5.0f, 1e-4f);
    EXPECT_GT(std::abs(c.position.x), 1.0f);
    // Scrolling dollies in, never through the target.
    CameraInput scroll;
    scroll.scroll = 500.0f;
    cam.update(scroll, 0.016);
    EXPECT_NEAR(glm::length(cam.camera().position - c.target), CameraController::kMinDistance,
                1e-4f);
    // WASD does nothing in orbit mode.
    CameraInput move;
    move.move = {0, 0, 1};
    EXPECT_FALSE(cam.update(move, 1.0));
}

TEST(CameraController, ResizeAspectAndMinimisedWindows) {
    EXPECT_FLOAT_EQ(*aspectRatio(1920, 1080), 16.0f / 9.0f);
    EXPECT_FLOAT_EQ(*aspectRatio(600, 800), 0.75f);
    EXPECT_FALSE(aspectRatio(0, 0).has_value());
    EXPECT_FALSE(aspectRatio(800, 0).has_value());
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

// The held keys' one table (both faces read it): each key its own axis and sign, Shift fast,
// opposite keys cancelling.
TEST(HeldKeys, EachKeyMovesAlongItsOwnAxis) {
    auto with = [](std::initializer_list<int> keys) {
        CameraInput in;
        applyHeldKeys(in,
                      [&](int k) { return std::find(keys.begin(), keys.end(), k) != keys.end(); });
        return in;
    };
    EXPECT_EQ(with({keycode::kW}).move, glm::vec3(0, 0, 1));
    EXPECT_EQ(with({keycode::kS}).move, glm::vec3(0, 0, -1));
    EXPECT_EQ(with({keycode::kD}).move, glm::vec3(1, 0, 0));
    EXPECT_EQ(with({keycode::kA}).move, glm::vec3(-1, 0, 0));
    EXPECT_EQ(with({keycode::kSpace}).move, glm::vec3(0, 1, 0));
    EXPECT_EQ(with({keycode::kLeftControl}).move, glm::vec3(0, -1, 0));
    EXPECT_EQ(with({keycode::kW, keycode::kS, keycode::kA}).move, glm::vec3(-1, 0, 0));
    EXPECT_FALSE(with({keycode::kW}).fast);
    EXPECT_TRUE(with({keycode::kW, keycode::kLeftShift}).fast);
    EXPECT_TRUE(with({keycode::kRightShift}).fast);
    EXPECT_EQ(with({keycode::kX, keycode::kB}).move, glm::vec3(0));
}

}  // namespace
}  // namespace phonglab
