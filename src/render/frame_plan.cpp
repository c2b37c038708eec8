// The instanced frame's plan: frustum culling, occlusion culling nearest first, the drawing
// order and its runs.
#include "render/frame_plan.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "geometry/frustum.h"

namespace phonglab {

const FramePlan& FramePlanner::plan(const LightingFrame& f, std::span<const MeshExtent> meshes,
                                    const PlanSettings& settings) {
    // Culling: outside the frustum, then, nearest first, behind the objects already kept (the
    // occlusion buffer: llvmpipe's cost is per triangle and per fragment, and in a dense grid
    // most objects are hidden). Keys: bits 32-43 the depth, 0-31 the object.
    plan_.objects.clear();
    plan_.runs.clear();
    plan_.culled = plan_.occluded = 0;
    const Frustum frustum(f.projection * f.view);
    auto sphereOf = [&](const ObjectFrame& o, const MeshExtent& mesh) {
        const glm::mat3 m(o.model);
        const float scale =
            std::sqrt(std::max({glm::dot(m[0], m[0]), glm::dot(m[1], m[1]), glm::dot(m[2], m[2])}));
        return std::pair(glm::vec3(o.model * glm::vec4(mesh.centre, 1.0f)), mesh.radius * scale);
    };
    nearFirst_.clear();
    sizeAndDepth_.resize(f.objects.size());  // grows only: no allocation in a steady frame
    for (std::size_t i = 0; i < f.objects.size(); ++i) {
        const ObjectFrame& o = f.objects[i];
        const auto [centre, radius] = sphereOf(o, meshes[o.mesh]);
        if (!frustum.maySee(centre, radius)) {
            ++plan_.culled;
            continue;
        }
        const float depth = -(f.view * glm::vec4(centre, 1.0f)).z;
        sizeAndDepth_[i] = {radius, depth};  // for the occlusion pass, not computed again
        const auto bucket =
            static_cast<std::uint64_t>(std::clamp(depth / settings.farPlane, 0.0f, 1.0f) * 4095.0f);
        nearFirst_.push_back(bucket << 32 | i);
    }
    std::sort(nearFirst_.begin(), nearFirst_.end());

    // The drawing order: first the group (maps, mesh slot and winding), so that a group's
    // instances are consecutive; within a group nearer objects first, so that the depth test
    // rejects the fragments they hide before those are shaded.
    const bool occlusionCulling = settings.occlusionCulling;
    if (occlusionCulling) occlusion_.reset(settings.width, settings.height, 4, f.projection);
    // An object smaller than a cell on screen covers no cell whole: not worth rasterizing.
    const float cellsPerUnit = f.projection[1][1] * 0.5f * static_cast<float>(occlusion_.height());
    order_.clear();
    for (const std::uint64_t k : nearFirst_) {
        const std::size_t i = k & 0xffffffffu;
        const ObjectFrame& o = f.objects[i];
        const MeshExtent& mesh = meshes[o.mesh];
        if (occlusionCulling) {
            const auto [radius, depth] = sizeAndDepth_[i];
            const glm::mat4 toView = f.view * o.model;
            std::array<glm::vec3, 8> box;
            for (std::size_t c = 0; c < 8; ++c) {
                const glm::vec3 local(c & 1 ? mesh.bounds.max.x : mesh.bounds.min.x,
                                      c & 2 ? mesh.bounds.max.y : mesh.bounds.min.y,
                                      c & 4 ? mesh.bounds.max.z : mesh.bounds.min.z);
                box[c] = glm::vec3(toView * glm::vec4(local, 1.0f));
            }
            if (!occlusion_.maySeeBox(box)) {
                ++plan_.occluded;
                continue;
            }
            if (!mesh.occluder.empty() && radius * cellsPerUnit > depth) {
                occluderCorners_.clear();
                for (const glm::vec3& p : mesh.occluder) {
                    occluderCorners_.emplace_back(toView * glm::vec4(p, 1.0f));
                }
                occlusion_.addConvex(occluderCorners_);
            }
        }
        const std::uint64_t group =
            std::uint64_t{mapSetOf(o)} << 33 | std::uint64_t{o.mesh} << 1 | (o.mirrored ? 1u : 0u);
        order_.emplace_back(group, k);
    }
    std::sort(order_.begin(), order_.end());

    for (const auto& [group, k] : order_) {
        const auto index = static_cast<std::uint32_t>(k & 0xffffffffu);
        const ObjectFrame& o = f.objects[index];
        const std::uint32_t mapSet = mapSetOf(o);
        if (plan_.runs.empty() || plan_.runs.back().mesh != o.mesh ||
            plan_.runs.back().mirrored != o.mirrored || plan_.runs.back().mapSet != mapSet) {
            plan_.runs.push_back({o.mesh, o.mirrored, mapSet, plan_.objects.size(), 0});
        }
        ++plan_.runs.back().count;
        plan_.objects.push_back(index);
    }
    return plan_;
}

}  // namespace phonglab
