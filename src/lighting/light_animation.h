// Exercise 1: the light moving along a sin/cos path over time.
#pragma once

#include <glm/vec3.hpp>

namespace phonglab {

// The light's position at time t seconds: (1 + 2 sin t, sin(t / 2), z), z kept from the scene.
glm::vec3 animatedLightPosition(double t, float z);

// The Materials chapter's light colour at time t seconds: (sin 2t, sin 0.7t, sin 1.3t). Its
// channels go negative half the time, as the chapter's do (the light then takes light away).
glm::vec3 animatedLightColor(double t);

}  // namespace phonglab
