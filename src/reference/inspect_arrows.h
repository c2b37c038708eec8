// The vectors at an inspected surface point as arrows: N blue, L yellow (each light), V white,
// R red, H green, each 0.5 long, from the CPU reference's figures at the pixel.
#pragma once

#include <optional>

#include "lighting/vector_colours.h"
#include "reference/pixel_ledger.h"
#include "scene/overlay_lines.h"
#include "scene/scene.h"

namespace phonglab {

inline constexpr float kArrowLength = 0.5f;

// One vector's arrow at the point: its letter, base and tip (world space), its colour.
struct LabelledArrow {
    ModelVector vector;
    glm::vec3 from{0.0f};
    glm::vec3 tip{0.0f};
};
// The arrows of a world-space ledger: N, L (light 0), V, R, H, each kArrowLength long.
std::vector<LabelledArrow> labelledArrows(const PixelLedger& worldLedger);

// The arrows at pixel (x, y) (x right, y down) of the scene, in world space; none when the
// pixel shows no object.
std::vector<OverlayLine> inspectArrows(const Scene& scene, int x, int y,
                                       const MeshSource& meshes = builtInMesh);
// The same from a world-space ledger already made (the lab makes one a frame for its panel).
std::vector<OverlayLine> inspectArrows(const PixelLedger& worldLedger);

// The object under pixel (x, y) and the point hit, in that object's own coordinates (so that it
// stays on the surface when things move); nullopt when no object is there.
struct ObjectPoint {
    std::size_t object = 0;
    glm::vec3 local{0.0f};
};
std::optional<ObjectPoint> pickObjectPoint(const Scene& scene, int x, int y,
                                           const MeshSource& meshes = builtInMesh);

// The pixel (x right, y down) where that point is seen now; nullopt when it is off the image or
// behind the camera.
std::optional<std::pair<int, int>> pixelOf(const Scene& scene, const ObjectPoint& point);

}  // namespace phonglab
