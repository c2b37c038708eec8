// The GL image against the CPU reference: interior masks and the thresholds every GL test (and
// `phonglab sweep --check`) holds an image to.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "image/image_compare.h"
#include "reference/reference_renderer.h"

namespace phonglab {

// Pixels whose 3x3 neighbourhood (inside the image) all hit the same surface as the centre:
// away from edges, where rasterizer coverage rules and ray casting may legitimately disagree.
// And not where the maps are sampled on an edge (ReferenceImage::ties' kSampleEdgeBit).
// `coarseWeights`: also not where a sampler with 4-bit filter weights may differ by more than
// the spine (kWeightBoundBit): a browser's WebGL, whose weights are its own.
std::vector<bool> interiorMask(const ReferenceImage& ref, SurfaceKind kind,
                               bool coarseWeights = false);

struct Tolerance {
    int maxDiff;      // in 1/255 steps, any channel
    double meanDiff;  // in 1/255 steps, per channel
};

struct ReferenceComparison {
    ImageDifference object;      // lit-object interior
    ImageDifference lightCube;   // light-cube interior
    ImageDifference background;  // background interior
};

ReferenceComparison compareWithReference(const Image& actual, const ReferenceImage& expected,
                                         bool coarseWeights = false);

// The spine's contract: lit object max <= 3/255 and mean <= 0.5/255 per channel (float
// evaluation order, pow and interpolation differ between GPU and CPU by far less than that,
// while any wrong term moves whole faces by tens of steps); light cube and background are
// constant colours, exact up to one rounding step. Those have a max only: a mean can be no
// larger than the max, so a mean threshold of its own would never be the one that fails.
inline constexpr Tolerance kObjectTolerance{3, 0.5};
inline constexpr int kFlatMaxDiff = 1;  // in 1/255 steps, any channel

bool withinSpine(const ReferenceComparison& c);
std::string describe(const ReferenceComparison& c);

}  // namespace phonglab
