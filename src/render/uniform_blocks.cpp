// Filling the std140 blocks from a LightingFrame.
#include "render/uniform_blocks.h"

#include <algorithm>
#include <cstring>

namespace phonglab::std140 {

namespace {
Mat3 toStd140(const glm::mat3& m) {
    return {{glm::vec4(m[0], 0.0f), glm::vec4(m[1], 0.0f), glm::vec4(m[2], 0.0f)}};
}
}  // namespace

FrameBlock frameBlock(const LightingFrame& f) {
    FrameBlock b{};
    b.view = f.view;
    b.projection = f.projection;
    b.normalToWorld = toStd140(f.normalToWorld);
    b.viewPos = f.viewPos;
    b.lightCount = static_cast<std::int32_t>(f.lights.size());
    for (std::size_t i = 0; i < f.lights.size() && i < kMaxLights; ++i) {
        packFields(kLightFields, kLightLayout, &f.lights[i], b.lights[i].bytes);
    }
    return b;
}

std::size_t packMaterials(std::span<const MaterialSpec> materials, MaterialBlock& out) {
    const std::size_t n = std::min(materials.size(), kMaxMaterials);
    for (std::size_t m = 0; m < n; ++m) {
        const Material resolved = resolveMaterial(materials[m]);
        packFields(kMaterialFields, kMaterialLayout, &resolved,
                   out.bytes + m * kMaterialLayout.size);
    }
    return n * kMaterialLayout.size;
}

}  // namespace phonglab::std140
