// Difference images for people: a heat map of |a - b| and images side by side.
#pragma once

#include <span>

#include "image/image.h"

namespace phonglab {

// The largest per-channel |a - b| at each pixel, times `amplify`, as a heat map: black (equal),
// blue, red, yellow, white (255 or more). a and b have the same size.
Image heatMap(const Image& a, const Image& b, double amplify);

// The images left to right on one row, each vertically centred, `gap` background pixels apart.
Image sideBySide(std::span<const Image> images, int gap = 4, Rgba8 background = {0, 0, 0, 255});

}  // namespace phonglab
