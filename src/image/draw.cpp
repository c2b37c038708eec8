// A DDA line (one sample a step along the longer axis) and a disc by its bounding box.
#include "image/draw.h"

#include <algorithm>
#include <cmath>

namespace phonglab {

namespace {
void plot(Image& img, int x, int y, Rgba8 c) {
    if (x >= 0 && y >= 0 && x < img.width() && y < img.height()) img.at(x, y) = c;
}
}  // namespace

void drawLine(Image& img, float x0, float y0, float x1, float y1, Rgba8 color) {
    const float steps = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1.0f});
    const int n = static_cast<int>(std::ceil(steps));
    for (int i = 0; i <= n; ++i) {
        const float t = static_cast<float>(i) / static_cast<float>(n);
        plot(img, static_cast<int>(std::lround(x0 + (x1 - x0) * t)),
             static_cast<int>(std::lround(y0 + (y1 - y0) * t)), color);
    }
}

void drawDot(Image& img, float x, float y, float radius, Rgba8 color) {
    for (int py = static_cast<int>(std::floor(y - radius)); py <= static_cast<int>(y + radius);
         ++py) {
        for (int px = static_cast<int>(std::floor(x - radius)); px <= static_cast<int>(x + radius);
             ++px) {
            const float dx = static_cast<float>(px) - x, dy = static_cast<float>(py) - y;
            if (dx * dx + dy * dy <= radius * radius) plot(img, px, py, color);
        }
    }
}

}  // namespace phonglab
