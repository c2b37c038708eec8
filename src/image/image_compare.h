// Comparing two images over a set of pixels, and a difference image for people to look at.
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"

namespace phonglab {

struct ImageDifference {
    std::size_t pixels = 0;          // how many pixels were compared
    int maxDiff = 0;                 // largest |a - b| of any R, G or B channel, in 1/255 steps
    int channelMax[3] = {0, 0, 0};   // the largest |a - b| of R, of G and of B
    double meanDiff[3] = {0, 0, 0};  // mean |a - b| per channel over the compared pixels
    double worstMean() const;
    int worstX = -1, worstY = -1;  // where maxDiff is
};

// Compares R, G and B of a and b (same size) at the pixels where mask is true (width * height,
// rows top first). An empty mask compares every pixel.
ImageDifference compareImages(const Image& a, const Image& b, const std::vector<bool>& mask = {});

// How many pixels (of the mask's, or all) differ by more than `threshold` in some channel.
std::size_t pixelsOver(const Image& a, const Image& b, int threshold,
                       const std::vector<bool>& mask = {});

// |a - b| per channel, times `gain` and clamped, on black; masked-out pixels dark blue, so that
// a reader can tell "not compared" from "equal".
Image differenceImage(const Image& a, const Image& b, const std::vector<bool>& mask = {},
                      int gain = 16);

}  // namespace phonglab
