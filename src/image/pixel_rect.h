// A rectangle of an image's or a viewport's pixels: the renderer draws into one, the lab's split
// view is one.
#pragma once

namespace phonglab {

// x right and y down from its top-left pixel.
struct PixelRect {
    int x = 0;
    int y = 0;
    int width = 1;
    int height = 1;
};

}  // namespace phonglab
