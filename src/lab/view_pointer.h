// The left button on the 3D view as both faces see it (the window's GLFW events, the page's
// pointer events): each press, move and release in the view's pixels goes through one
// ViewGesture, a drag that took the split's divider moves it, a click is the inspect tool's pick,
// and whether the camera turns is decided here, so that the window and the page behave alike
// (the 4-pixel click slop, picking on the release, orbiting by a drag while inspecting).
#pragma once

#include <optional>

#include "lab/camera_controller.h"
#include "lab/lab_state.h"
#include "lab/view_gesture.h"

namespace phonglab {

class ViewPointer {
  public:
    // How near the divider's line a press takes it, in pixels.
    static constexpr double kDividerReach = 6.0;

    // A left press at `at` (the view's pixels, from its top-left); `elsewhere`: over a panel or
    // window of the face's own that lies over the view.
    void press(const LabState& s, ViewPoint at, bool elsewhere = false);
    // The pointer at `at`, the button down: a drag of the divider puts it there.
    void move(LabState& s, ViewPoint at);
    // The left button went up at `at`: the pressed point when the gesture was a click on the
    // view (the inspect tool picks it).
    std::optional<ViewPoint> release(LabState& s, ViewPoint at);

    // Whether the camera turns this frame: `buttonDown` is its look button's (flying: the right
    // one; orbiting: the left, which turns only in a drag of the view's own, not one that took
    // the divider or started elsewhere, nor the inspect tool's click).
    bool looks(CameraMode mode, bool buttonDown) const;
    ViewGestureKind kind() const { return gesture_.kind(); }

  private:
    ViewGesture gesture_;
};

}  // namespace phonglab
