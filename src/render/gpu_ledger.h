// The pixel ledger from the GL shader: the figures of reference/pixel_ledger.h, rendered into
// float targets by the object program's LEDGER variant and read back at the pixel.
#pragma once

#include "reference/pixel_ledger.h"
#include "render/scene_renderer.h"

namespace phonglab {

// Pixel (x, y) (x right, y down) of `scene`, drawn with `renderer` (each pass
// described by its draw: nothing on the renderer changes).
// The hit is the caller's (from the reference); the figures are GL's. Under vertex evaluation
// the per-fragment figures are those per-fragment lighting gives at the same point, and the
// colour is the Gouraud pixel's; the corners stay the reference's (GL does not keep them).
PixelLedger gpuLedger(SceneRenderer& renderer, const Scene& scene, int x, int y,
                      const PixelLedger& reference);

}  // namespace phonglab
