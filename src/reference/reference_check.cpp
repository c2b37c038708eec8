// Interior masks and the spine's thresholds.
#include "reference/reference_check.h"

#include <sstream>

namespace phonglab {

std::vector<bool> interiorMask(const ReferenceImage& ref, SurfaceKind kind, bool coarseWeights) {
    const int w = ref.color.width();
    const int h = ref.color.height();
    std::vector<bool> mask(static_cast<std::size_t>(w) * h, false);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const SurfaceId centre = ref.surfaceAt(x, y);
            if (centre.kind() != kind) continue;
            bool interior = true;
            for (int dy = -1; dy <= 1 && interior; ++dy) {
                for (int dx = -1; dx <= 1 && interior; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    interior = ref.surfaceAt(nx, ny) == centre;
                }
            }
            // A map sampled on an edge is on an edge too: GL may be on its other side.
            const std::size_t at = static_cast<std::size_t>(y) * w + x;
            const std::uint8_t unsure = kSampleEdgeBit | (coarseWeights ? kWeightBoundBit : 0);
            if (!ref.ties.empty() && (ref.ties[at] & unsure) != 0) interior = false;
            mask[at] = interior;
        }
    }
    return mask;
}

ReferenceComparison compareWithReference(const Image& actual, const ReferenceImage& expected,
                                         bool coarseWeights) {
    return {compareImages(actual, expected.color,
                          interiorMask(expected, SurfaceKind::Object, coarseWeights)),
            compareImages(actual, expected.color, interiorMask(expected, SurfaceKind::LightCube)),
            compareImages(actual, expected.color, interiorMask(expected, SurfaceKind::Background))};
}

bool withinSpine(const ReferenceComparison& c) {
    return c.object.maxDiff <= kObjectTolerance.maxDiff &&
           c.object.worstMean() <= kObjectTolerance.meanDiff &&
           c.lightCube.maxDiff <= kFlatMaxDiff && c.background.maxDiff <= kFlatMaxDiff;
}

std::string describe(const ReferenceComparison& c) {
    std::ostringstream s;
    auto one = [&](const char* label, const ImageDifference& d) {
        s << label << ": " << d.pixels << " px, max " << d.maxDiff << "/255";
        if (d.maxDiff > 0) s << " at (" << d.worstX << "," << d.worstY << ")";
        s << ", mean " << d.worstMean() << "/255; ";
    };
    one("object", c.object);
    one("light cube", c.lightCube);
    one("background", c.background);
    return s.str();
}

}  // namespace phonglab
