// The vectors at an inspected surface point as arrows: N blue, L yellow (each light), V white,
// R red, H green, each 0.5 long, from the CPU reference's figures at the pixel.
#pragma once

#include <optional>

#include "scene/overlay_lines.h"
#include "scene/scene.h"

namespace phonglab {

inline constexpr float kArrowLength = 0.5f;

// The arrows at pixel (x, y) (x right, y down) of the scene, in world space; none when the
// pixel shows no object.
std::vector<OverlayLine> inspectArrows(const Scene& scene, int x, int y);

}  // namespace phonglab
