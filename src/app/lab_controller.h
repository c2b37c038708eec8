// What the desktop lab and the web page do alike with a LabState, written once: the light's
// clock (exercise 1) and the split view's divider. No window, no GL: both front ends call these.
#pragma once

#include "app/lab_state.h"
#include "render/scene_renderer.h"

namespace phonglab {

// The light path's period: sin T repeats every 2 pi seconds, sin T/2 every 4 pi; the time
// slider's range.
inline constexpr double kLightPathPeriod = 4.0 * 3.14159265358979323846;

// Runs the clock `dt` seconds (when playing) and puts light 0 on the path at its time, or off
// it. The clock wraps at the period, so a copied --time stays exact however long a lab has run.
void advanceLightClock(LabState& state, double dt);

// The divider's pixel column in the view: at least 1 and at most width - 1, so that both sides
// keep a column.
int dividerColumn(const LabState& state);

// The part of the view right of the divider, where the split's other shading is drawn.
PixelRect splitRegion(const LabState& state);

}  // namespace phonglab
