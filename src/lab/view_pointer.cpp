// The view's pointer: the gesture, the divider's drag, the camera's button.
#include "lab/view_pointer.h"

#include <cmath>

#include "lab/lab_controller.h"

namespace phonglab {

void ViewPointer::press(const LabState& s, ViewPoint at, bool elsewhere) {
    const bool outside =
        at.x < 0.0 || at.y < 0.0 || at.x >= s.scene.width || at.y >= s.scene.height;
    const bool onDivider =
        s.split.on && std::abs(at.x - static_cast<double>(dividerColumn(s))) <= kDividerReach;
    gesture_.press(at, onDivider, elsewhere || outside, s.inspectTool);
}

void ViewPointer::move(LabState& s, ViewPoint at) {
    gesture_.move(at);
    if (gesture_.kind() == ViewGestureKind::Divider) setDividerAt(s, at.x);
}

std::optional<ViewPoint> ViewPointer::release(LabState& s, ViewPoint at) {
    // A press and its release may come in one frame: the divider goes where the button rose.
    if (gesture_.kind() == ViewGestureKind::Divider) setDividerAt(s, at.x);
    return gesture_.release(at);
}

bool ViewPointer::looks(CameraMode mode, bool buttonDown) const {
    if (gesture_.kind() == ViewGestureKind::Divider) return false;
    if (mode == CameraMode::Orbit) return buttonDown && gesture_.kind() == ViewGestureKind::Camera;
    return buttonDown;
}

}  // namespace phonglab
