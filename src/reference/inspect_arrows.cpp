// Arrows from the pixel ledger, in world space.
#include "reference/inspect_arrows.h"

#include <cmath>

#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "reference/pixel_ledger.h"
#include "reference/reference_renderer.h"

namespace phonglab {

std::vector<OverlayLine> inspectArrows(const Scene& scene, int x, int y, const MeshSource& meshes) {
    Scene world = scene;
    world.shading.space = LightingSpace::World;  // the ledger's vectors in world space
    return inspectArrows(referenceLedger(world, x, y, meshes));
}

std::vector<OverlayLine> inspectArrows(const PixelLedger& l) {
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

std::optional<ObjectPoint> pickObjectPoint(const Scene& scene, int x, int y,
                                           const MeshSource& meshes) {
    Scene world = scene;
    world.shading.space = LightingSpace::World;  // the hit's position in world space
    if (world.shading.mistake == Mistake::MixedSpaces) world.shading.mistake = Mistake::None;
    const ReferenceRenderer ref(world, meshes);
    const auto hit = ref.trace(x, y);
    if (!hit || hit->surface.kind() != SurfaceKind::Object) return std::nullopt;
    const std::size_t i = hit->surface.index();
    const glm::vec4 local = glm::inverse(ref.frame().objects[i].model) * glm::vec4(hit->fragPos, 1);
    return ObjectPoint{i, glm::vec3(local) / local.w};
}

std::optional<std::pair<int, int>> pixelOf(const Scene& scene, const ObjectPoint& point) {
    if (point.object >= frameObjectCount(scene)) return std::nullopt;
    const glm::vec4 world = frameObjectModel(scene, point.object) * glm::vec4(point.local, 1);
    const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
    const glm::vec4 clip =
        projectionMatrix(scene.camera, aspect) * viewMatrix(scene.camera) * world;
    if (clip.w <= 0.0f) return std::nullopt;
    const float px = (clip.x / clip.w + 1.0f) * 0.5f * static_cast<float>(scene.width);
    const float py = (1.0f - clip.y / clip.w) * 0.5f * static_cast<float>(scene.height);
    const int x = static_cast<int>(std::floor(px));
    const int y = static_cast<int>(std::floor(py));
    if (x < 0 || y < 0 || x >= scene.width || y >= scene.height) return std::nullopt;
    return std::make_pair(x, y);
}

}  // namespace phonglab
