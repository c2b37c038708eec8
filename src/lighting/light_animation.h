// Exercise 1: the light moving along a sin/cos path over time.
#pragma once

#include <glm/vec3.hpp>

namespace phonglab {

// The light's position at time t seconds: (1 + 2 sin t, sin(t / 2), z), z kept from the scene.
glm::vec3 animatedLightPosition(double t, float z);

}  // namespace phonglab
