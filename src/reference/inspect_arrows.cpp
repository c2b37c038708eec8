// Arrows from the pixel ledger, in world space.
#include "reference/inspect_arrows.h"

#include "reference/pixel_ledger.h"

namespace phonglab {

std::vector<OverlayLine> inspectArrows(const Scene& scene, int x, int y) {
    Scene world = scene;
    world.shading.space = LightingSpace::World;  // the ledger's vectors in world space
    const PixelLedger l = referenceLedger(world, x, y);
    std::vector<OverlayLine> out;
    if (l.hit != SurfaceKind::Object) return out;
    const glm::vec3 p = l.position;
    addArrow(out, p, l.normal, kArrowLength, {0.2f, 0.4f, 1.0f});
    for (const LightLedger& light : l.lights) {
        addArrow(out, p, light.toLight, kArrowLength, {1.0f, 0.9f, 0.1f});
    }
    if (!l.lights.empty()) {
        const LightLedger& first = l.lights[0];
        addArrow(out, p, first.toViewer, kArrowLength, {1.0f, 1.0f, 1.0f});
        addArrow(out, p, first.reflected, kArrowLength, {1.0f, 0.15f, 0.1f});
        addArrow(out, p, first.halfway, kArrowLength, {0.1f, 0.9f, 0.2f});
    }
    return out;
}

}  // namespace phonglab
