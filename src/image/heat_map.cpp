// The heat map's colour ramp, and rows of images.
#include "image/heat_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace phonglab {

namespace {
// Black, blue, red, yellow, white at 0, 1/4, 1/2, 3/4 and 1: each step reads as "more" without
// a legend, and small differences are already visible as blue.
Rgba8 ramp(double t) {
    static constexpr std::array<std::array<double, 3>, 5> stops = {
        {{0, 0, 0}, {0, 0, 255}, {255, 0, 0}, {255, 255, 0}, {255, 255, 255}}};
    t = std::clamp(t, 0.0, 1.0) * 4.0;
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t), 3);
    const double f = t - static_cast<double>(i);
    auto mix = [&](std::size_t c) {
        return static_cast<std::uint8_t>(
            std::lround(stops[i][c] + (stops[i + 1][c] - stops[i][c]) * f));
    };
    return {mix(0), mix(1), mix(2), 255};
}
}  // namespace

Image heatMap(const Image& a, const Image& b, double amplify) {
    if (a.width() != b.width() || a.height() != b.height()) {
        throw std::invalid_argument("images of different sizes have no difference image");
    }
    Image out(a.width(), a.height());
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const Rgba8 p = a.at(x, y);
            const Rgba8 q = b.at(x, y);
            const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            out.at(x, y) = d == 0 ? Rgba8{0, 0, 0, 255} : ramp(d * amplify / 255.0);
        }
    }
    return out;
}

Image sideBySide(std::span<const Image> images, int gap, Rgba8 background) {
    int width = 0;
    int height = 0;
    for (const Image& img : images) {
        width += img.width();
        height = std::max(height, img.height());
    }
    if (!images.empty()) width += gap * static_cast<int>(images.size() - 1);
    Image out(std::max(width, 1), std::max(height, 1), background);
    int left = 0;
    for (const Image& img : images) {
        const int top = (height - img.height()) / 2;
        for (int y = 0; y < img.height(); ++y) {
            for (int x = 0; x < img.width(); ++x) out.at(left + x, top + y) = img.at(x, y);
        }
        left += img.width() + gap;
    }
    return out;
}

}  // namespace phonglab
