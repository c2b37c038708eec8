// What the desktop lab and the web page do alike with a LabState, written once: the light's
// clock (exercise 1) and the split view's divider. No window, no GL: both front ends call these.
#pragma once

#include <optional>
#include <string>

#include "geometry/mesh.h"
#include "image/pixel_rect.h"
#include "lab/lab_state.h"
#include "reference/inspect_arrows.h"
#include "reference/pixel_ledger.h"

namespace phonglab {

// The light path's period: sin T repeats every 2 pi seconds, sin T/2 every 4 pi; the time
// slider's range.
inline constexpr double kLightPathPeriod = 4.0 * 3.14159265358979323846;
// The Materials chapter's light colour (sin 2t, sin 0.7t, sin 1.3t) repeats after 20 pi.
inline constexpr double kLightColorPeriod = 20.0 * 3.14159265358979323846;

// Runs the clock `dt` seconds (when playing) and puts light 0 on the path at its time, or off
// it. The clock wraps at the period, so a copied --time stays exact however long a lab has run.
void advanceLightClock(LabState& state, double dt);
// Play or pause the light's clock (P, the panel's play). Playing puts light 0 on exercise 1's
// path, unless the scene's light changes colour over time: the Materials chapter's light stays
// where it is while its colour runs (its path is the panel's box of its own).
void togglePlay(LabState& state);

// The divider's pixel column in the view: at least 1 and at most width - 1, so that both sides
// keep a column.
int dividerColumn(const LabState& state);
// The divider at `fraction` of the width, kept within 5% of either edge (a side too narrow to
// see is no split), or through the view's pixel column `x`: the panels' slider, a drag.
void setDivider(LabState& state, double fraction);
void setDividerAt(LabState& state, double x);

// Where the divider starts: through the middle of the largest object on screen (its bounding
// box's projection's middle column, as a fraction of the width), so that both sides show that
// object; 0.5 when none is in front of the camera.
float dividerThroughObjects(const Scene& scene);
// The split view on (its divider through the objects) or off: the B key and the panel.
void toggleSplit(LabState& state);

// The part of the view right of the divider, where the split's other shading is drawn.
PixelRect splitRegion(const LabState& state);

// Why `phonglab render` would refuse the scene as the lab draws it (validateScene), the split's
// right half too when it is on: empty when it would not. A key or a split can reach what a flag
// is refused (gouraud with lighting maps: drawn per vertex without them), so the lab says so.
std::string refusedAsDrawn(const LabState& state);

// The inspected point this frame: its pixel (it stays on its surface, so the pixel follows the
// camera and the object), its ledger from the CPU reference and from the GL shader, in world
// space, and their difference. No report when nothing is inspected, the point is out of view or
// hidden; an error of the reference (a mesh) or of GL (a shader) is said apart, and the other
// half kept.
struct Inspection {
    std::optional<InspectReport> report;
    std::string referenceError;
    std::string glError;
};
// The CPU half: the report with its `cpu` ledger, and the scene as its figures are given (world
// space), for the GL half.
Inspection inspectOnTheReference(const LabState& state, const MeshSource& meshes, Scene& world);
// The whole: `gl(world, x, y, cpu)` is the face's GL ledger of the pixel (render/gpu_ledger.h on
// its context), so that the model holds no GL of its own.
template <typename GlLedger>
Inspection inspectPoint(const LabState& state, const MeshSource& meshes, GlLedger gl) {
    Scene world;
    Inspection out = inspectOnTheReference(state, meshes, world);
    if (!out.report) return out;
    InspectReport& r = *out.report;
    try {
        r.gpu = gl(world, r.x, r.y, r.cpu);
        r.maxDifference = ledgerDifference(r.cpu, r.gpu);
    } catch (const std::exception& e) {
        out.glError = e.what();
    }
    return out;
}

// The side view (O, the inspect section's button): the camera turned to see the inspected
// point's arrows spread apart, while the lighting keeps the camera it left as its viewer (V would
// otherwise point at the new eye, a dot); called again, the camera and the viewer as they were.
// `cpu` is the inspected point's ledger now (none: nothing inspected, and the note says so).
// The note (state.lastNote) says which happened.
void toggleSideView(LabState& state, const PixelLedger* cpu);

// An inspected point's arrow on the screen: where the desktop lab and the page draw it thick,
// with its letter just past its tip.
struct ScreenArrow {
    ModelVector vector;
    glm::vec2 from{0.0f}, tip{0.0f};  // the view's pixels, x right, y down
    glm::vec2 label{0.0f};            // the letter's centre: 10 pixels past the tip
};
// Those of `arrows` (world space) in front of the scene's camera.
std::vector<ScreenArrow> screenArrows(const Scene& scene, const std::vector<LabelledArrow>& arrows);

}  // namespace phonglab
