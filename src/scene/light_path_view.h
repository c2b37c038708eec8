// The view of exercise 1's whole path: the default camera sees the cube's highlight, not the
// light's path (at t = 2 the light is out of its frame), so a scene that moves the light or draws
// its path, and names no camera, is seen from here.
#pragma once

#include "scene/scene.h"

namespace phonglab {

// A camera in front of the path of light 0 (x in [-1, 3], y in [-1, 1] at the light's z),
// looking at its centre from far enough for the default field of view to hold it and the cube
// with a margin; `scene`'s up vector and planes are kept.
Camera lightPathCamera(const Scene& scene);

// Whether a scene is one whose light moves or whose path is drawn.
inline bool showsLightPath(const Scene& scene) {
    return scene.time.has_value() || scene.lightPath;
}

}  // namespace phonglab
