// The left button's gesture on the view: what a press belongs to, when a click becomes a drag.
#include <gtest/gtest.h>

#include "lab/view_gesture.h"

namespace phonglab {
namespace {

TEST(ViewGesture, WithoutAPickToolAPressTurnsTheCameraAtOnce) {
    ViewGesture g;
    g.press({100, 100}, false, false, false);
    EXPECT_EQ(g.kind(), ViewGestureKind::Camera);
    EXPECT_FALSE(g.release({100, 100}).has_value());  // no click to pick
    EXPECT_EQ(g.kind(), ViewGestureKind::None);
}

TEST(ViewGesture, WithThePickToolAClickIsAClickUntilItMovesPastTheSlop) {
    ViewGesture g;
    g.press({100, 100}, false, false, true);
    EXPECT_EQ(g.kind(), ViewGestureKind::Undecided);
    g.move({103, 102});  // a hand's tremor: still a click
    EXPECT_EQ(g.kind(), ViewGestureKind::Undecided);
    const auto click = g.release({102, 101});
    ASSERT_TRUE(click.has_value());
    EXPECT_EQ(click->x, 100);  // where it was pressed
    EXPECT_EQ(click->y, 100);

    g.press({100, 100}, false, false, true);
    g.move({100, 100 + ViewGesture::kClickSlop + 1});
    EXPECT_EQ(g.kind(), ViewGestureKind::Camera);
    g.move({100, 100});  // back where it started: still a drag
    EXPECT_EQ(g.kind(), ViewGestureKind::Camera);
    EXPECT_FALSE(g.release({100, 100}).has_value());
}

TEST(ViewGesture, AReleaseFarFromThePressInTheSameFrameIsADrag) {
    ViewGesture g;
    g.press({100, 100}, false, false, true);
    EXPECT_FALSE(g.release({140, 100}).has_value());
}

TEST(ViewGesture, TheDividerAndThePanelTakeThePressWhateverTheTool) {
    for (const bool picking : {false, true}) {
        ViewGesture g;
        g.press({200, 100}, true, false, picking);
        EXPECT_EQ(g.kind(), ViewGestureKind::Divider);
        g.move({260, 100});
        EXPECT_EQ(g.kind(), ViewGestureKind::Divider);  // never the camera
        EXPECT_FALSE(g.release({260, 100}).has_value());
        // The panel comes first, even over the divider's reach.
        g.press({200, 100}, true, true, picking);
        EXPECT_EQ(g.kind(), ViewGestureKind::Elsewhere);
        g.move({300, 100});
        EXPECT_EQ(g.kind(), ViewGestureKind::Elsewhere);
        EXPECT_FALSE(g.release({200, 100}).has_value());
    }
}

}  // namespace
}  // namespace phonglab
