// Masked per-channel image statistics.
#include "image/image_compare.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace phonglab {

double ImageDifference::worstMean() const {
    return std::max({meanDiff[0], meanDiff[1], meanDiff[2]});
}

namespace {
void requireSameSize(const Image& a, const Image& b, const std::vector<bool>& mask) {
    if (a.width() != b.width() || a.height() != b.height()) {
        throw std::invalid_argument("images of different sizes cannot be compared");
    }
    if (!mask.empty() && mask.size() != static_cast<std::size_t>(a.width()) * a.height()) {
        throw std::invalid_argument("the mask does not match the image size");
    }
}
}  // namespace

ImageDifference compareImages(const Image& a, const Image& b, const std::vector<bool>& mask) {
    requireSameSize(a, b, mask);
    ImageDifference d;
    double sum[3] = {0, 0, 0};
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            if (!mask.empty() && !mask[static_cast<std::size_t>(y) * a.width() + x]) continue;
            const Rgba8 p = a.at(x, y);
            const Rgba8 q = b.at(x, y);
            const int diff[3] = {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)};
            for (int c = 0; c < 3; ++c) {
                sum[c] += diff[c];
                d.channelMax[c] = std::max(d.channelMax[c], diff[c]);
                if (diff[c] > d.maxDiff) {
                    d.maxDiff = diff[c];
                    d.worstX = x;
                    d.worstY = y;
                }
            }
            ++d.pixels;
        }
    }
    for (int c = 0; c < 3; ++c) {
        d.meanDiff[c] = d.pixels > 0 ? sum[c] / static_cast<double>(d.pixels) : 0.0;
    }
    return d;
}

std::size_t pixelsOver(const Image& a, const Image& b, int threshold,
                       const std::vector<bool>& mask) {
    requireSameSize(a, b, mask);
    std::size_t n = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            if (!mask.empty() && !mask[static_cast<std::size_t>(y) * a.width() + x]) continue;
            const Rgba8 p = a.at(x, y);
            const Rgba8 q = b.at(x, y);
            const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            if (d > threshold) ++n;
        }
    }
    return n;
}

Image differenceImage(const Image& a, const Image& b, const std::vector<bool>& mask, int gain) {
    requireSameSize(a, b, mask);
    Image out(a.width(), a.height());
    auto amp = [gain](int u, int v) {
        return static_cast<std::uint8_t>(std::min(255, std::abs(u - v) * gain));
    };
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            if (!mask.empty() && !mask[static_cast<std::size_t>(y) * a.width() + x]) {
                out.at(x, y) = {0, 0, 40, 255};
                continue;
            }
            const Rgba8 p = a.at(x, y);
            const Rgba8 q = b.at(x, y);
            out.at(x, y) = {amp(p.r, q.r), amp(p.g, q.g), amp(p.b, q.b), 255};
        }
    }
    return out;
}

}  // namespace phonglab
