// FramePlanner: what an instanced frame draws, decided without GL: the objects outside the view
// frustum and those hidden behind nearer ones left out, the rest ordered (by mesh and winding,
// nearest first within each) and cut into runs of one draw call each. Plain data that unit
// tests check with no context; the renderer only executes it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/mesh.h"
#include "geometry/occlusion_buffer.h"
#include "scene/lighting_frame.h"

namespace phonglab {

// What the plan needs of a mesh: its box, a sphere around it, and its points as an occluder
// (empty when it is not a small closed convex shape).
struct MeshExtent {
    Bounds bounds;
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
    std::span<const glm::vec3> occluder;
};

// Consecutive objects drawn with one call: one mesh slot, one winding, one set of maps.
struct PlannedRun {
    std::uint32_t mesh = 0;  // into LightingFrame::meshes
    bool mirrored = false;
    // The objects' lighting maps: 0 for none, else their material's index + 1 (objects with
    // maps are drawn a material at a time, its textures bound).
    std::uint32_t mapSet = 0;
    std::size_t first = 0;  // into FramePlan::objects
    std::size_t count = 0;
};

struct FramePlan {
    std::vector<std::uint32_t> objects;  // into LightingFrame::objects, in drawing order
    std::vector<PlannedRun> runs;
    std::size_t culled = 0;    // outside the view frustum
    std::size_t occluded = 0;  // hidden behind nearer objects
};

struct PlanSettings {
    int width = 800;  // the viewport, for the occlusion buffer
    int height = 600;
    float farPlane = 100.0f;
    bool occlusionCulling = true;
};

// An object's PlannedRun::mapSet.
inline std::uint32_t mapSetOf(const ObjectFrame& o) {
    return o.maps != 0 ? o.materialIndex + 1 : 0;
}

// Keeps its buffers from frame to frame, so that a frame like the last one allocates nothing.
class FramePlanner {
  public:
    // `meshes[i]` is the extent of LightingFrame::meshes[i].
    const FramePlan& plan(const LightingFrame& f, std::span<const MeshExtent> meshes,
                          const PlanSettings& settings);

  private:
    FramePlan plan_;
    std::vector<std::uint64_t> nearFirst_;  // in the frustum, by depth alone
    // The visible objects' sort keys: the group (maps, mesh, winding), then depth and index.
    std::vector<std::pair<std::uint64_t, std::uint64_t>> order_;
    // By object: its bounding sphere's radius and its centre's depth, from the frustum pass.
    std::vector<std::pair<float, float>> sizeAndDepth_;
    std::vector<glm::vec3> occluderCorners_;  // one object's points in view space
    OcclusionBuffer occlusion_;
};

}  // namespace phonglab
