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

std::vector<LabelledArrow> labelledArrows(const PixelLedger& l) {
    std::vector<LabelledArrow> out;
    if (l.hit != SurfaceKind::Object) return out;
    const glm::vec3 p = l.position;
    auto add = [&](ModelVector v, const glm::vec3& d) {
        if (glm::length(d) > 0.0f) out.push_back({v, p, p + glm::normalize(d) * kArrowLength});
    };
    add(ModelVector::N, l.normal);
    if (!l.lights.empty()) {
        const LightLedger& first = l.lights[0];
        add(ModelVector::L, first.toLight);
        add(ModelVector::V, first.toViewer);
        add(ModelVector::R, first.reflected);
        add(ModelVector::H, first.halfway);
    }
    return out;
}

std::vector<OverlayLine> inspectArrows(const PixelLedger& l) {
    std::vector<OverlayLine> out;
    if (l.hit != SurfaceKind::Object) return out;
    for (const LabelledArrow& a : labelledArrows(l)) {
        addArrow(out, a.from, a.tip - a.from, kArrowLength, vectorColour(a.vector));
    }
    // Every light's L (the labelled one is light 0's).
    for (std::size_t i = 1; i < l.lights.size(); ++i) {
        addArrow(out, l.position, l.lights[i].toLight, kArrowLength, vectorColour(ModelVector::L));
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
