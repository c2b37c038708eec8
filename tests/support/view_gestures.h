// The left button's gestures on the 3D view with what each must do, one table that the window's
// test (tests/e2e, real X input) and the page's (tests/web, real DevTools input) both run: the
// two faces of the lab model must give the same results (lab/view_pointer.h).
#pragma once

#include <vector>

namespace phonglab::test {

// A point of a gesture in a 400x300 view; `fromDivider`: x is counted from the split's divider.
struct GesturePoint {
    int x = 0, y = 0;
    bool fromDivider = false;
};

struct ViewGestureCase {
    const char* name;
    bool inspectTool;  // I
    bool split;        // B
    // Pressed at the first point, moved through the others, released at the last.
    std::vector<GesturePoint> path;
    bool picks;         // a point is inspected after, at the pressed pixel
    bool orbits;        // the camera turned (orbit mode: the left button turns)
    bool movesDivider;  // the divider followed to the last point's column
};

inline const std::vector<ViewGestureCase>& viewGestureCases() {
    static const std::vector<ViewGestureCase> cases = {
        {"a click with the inspect tool picks and does not orbit",
         true,
         false,
         {{150, 200}, {150, 200}},
         true,
         false,
         false},
        {"a press moved 3 pixels is still a click",
         true,
         false,
         {{150, 200}, {152, 201}, {153, 201}},
         true,
         false,
         false},
        {"a drag with the inspect tool orbits and picks nothing",
         true,
         false,
         {{250, 100}, {258, 104}, {266, 108}, {274, 112}, {282, 116}, {290, 120}},
         false,
         true,
         false},
        {"a drag without the inspect tool orbits",
         false,
         false,
         {{150, 150}, {158, 155}, {166, 160}, {174, 165}, {182, 170}},
         false,
         true,
         false},
        {"a drag of the divider moves it and does not orbit",
         false,
         true,
         {{0, 150, true}, {15, 151, true}, {30, 153, true}, {45, 156, true}, {60, 160, true}},
         false,
         false,
         true},
        {"a drag away from the divider orbits and leaves it",
         false,
         true,
         {{-120, 150, true},
          {-112, 155, true},
          {-104, 160, true},
          {-96, 165, true},
          {-90, 170, true}},
         false,
         true,
         false},
    };
    return cases;
}

}  // namespace phonglab::test
