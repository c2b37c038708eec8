// The gesture's states: a press decides what it belongs to, a move past the slop makes a click a
// drag, the release ends it.
#include "lab/view_gesture.h"

#include <cmath>

namespace phonglab {

void ViewGesture::press(ViewPoint at, bool onDivider, bool elsewhere, bool picking) {
    pressedAt_ = at;
    kind_ = elsewhere   ? ViewGestureKind::Elsewhere
            : onDivider ? ViewGestureKind::Divider
            : picking   ? ViewGestureKind::Undecided
                        : ViewGestureKind::Camera;
}

void ViewGesture::move(ViewPoint at) {
    if (kind_ == ViewGestureKind::Undecided &&
        std::hypot(at.x - pressedAt_.x, at.y - pressedAt_.y) > kClickSlop) {
        kind_ = ViewGestureKind::Camera;
    }
}

std::optional<ViewPoint> ViewGesture::release(ViewPoint at) {
    move(at);
    const bool click = kind_ == ViewGestureKind::Undecided;
    kind_ = ViewGestureKind::None;
    if (click) return pressedAt_;
    return std::nullopt;
}

}  // namespace phonglab
