// A left-button gesture on the 3D view: a click (released about where it was pressed), a drag
// of the camera, or a drag of the split's divider, decided from the window's own events so that
// the camera, the divider and the inspect tool never disagree (ImGui sees a press a frame late).
#pragma once

#include <optional>

namespace phonglab {

struct ViewPoint {
    double x = 0.0, y = 0.0;  // framebuffer pixels from the window's top-left
};

enum class ViewGestureKind {
    None,       // the button is up
    Undecided,  // pressed, not yet moved past the click's slop (a pick tool waits to see)
    Camera,     // a drag that turns the camera
    Divider,    // a drag that moves the split's divider
    Elsewhere,  // pressed on the panel or an ImGui window: not the view's
};

class ViewGesture {
  public:
    // A press moved by no more than this is a click.
    static constexpr double kClickSlop = 4.0;

    // A left press at `at`. `onDivider`: within reach of the divider's line; `elsewhere`: over the
    // panel or another ImGui window; `picking`: the inspect tool is on, so a press is a click
    // until it moves (otherwise it turns the camera at once).
    void press(ViewPoint at, bool onDivider, bool elsewhere, bool picking);
    // The pointer is at `at` with the button still down.
    void move(ViewPoint at);
    // The button went up at `at`: the press's point if the gesture was a click on the view.
    std::optional<ViewPoint> release(ViewPoint at);

    ViewGestureKind kind() const { return kind_; }

  private:
    ViewGestureKind kind_ = ViewGestureKind::None;
    ViewPoint pressedAt_;
};

}  // namespace phonglab
