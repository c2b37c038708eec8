// The side view of an inspected point: a camera that sees its arrows spread apart. From the
// default camera N, L, R and V lie nearly on one screen line and V, pointing at the camera, is a
// dot; seen from the side the angles between them are there to read.
#pragma once

#include <vector>

#include "reference/inspect_arrows.h"
#include "scene/scene.h"

namespace phonglab {

// The smallest angle on screen, in degrees, between any two of the N, L, R and V arrows as
// `camera` draws them into a view of `aspect` (width / height); 0 when one is shorter on
// screen than a tenth of the view's height (seen end on) or behind the camera.
float smallestScreenAngle(const Camera& camera, const std::vector<LabelledArrow>& arrows,
                          float aspect);

// The camera looking at the arrows' base from the side of the surface the normal points to,
// from the direction that makes smallestScreenAngle largest; `current`'s fov, planes and up are
// kept, and its distance is such that the arrows fill about half of the view.
Camera sideViewCamera(const Camera& current, const std::vector<LabelledArrow>& arrows,
                      float aspect);

}  // namespace phonglab
