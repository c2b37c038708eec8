// Drawing into an Image on the CPU: lines and dots, for plots written as PNG.
#pragma once

#include "image/image.h"

namespace phonglab {

// A line from (x0, y0) to (x1, y1) in pixels (x right, y down), one pixel wide; pixels outside
// the image are skipped.
void drawLine(Image& img, float x0, float y0, float x1, float y1, Rgba8 color);

// A filled disc.
void drawDot(Image& img, float x, float y, float radius, Rgba8 color);

}  // namespace phonglab
