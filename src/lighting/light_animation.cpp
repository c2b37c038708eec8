// Exercise 1's light path.
#include "lighting/light_animation.h"

#include <cmath>

namespace phonglab {

glm::vec3 animatedLightPosition(double t, float z) {
    // Evaluated in double so that a large --time keeps its precision before narrowing.
    return {static_cast<float>(1.0 + 2.0 * std::sin(t)), static_cast<float>(std::sin(t / 2.0)), z};
}

glm::vec3 animatedLightColor(double t) {
    return {static_cast<float>(std::sin(t * 2.0)), static_cast<float>(std::sin(t * 0.7)),
            static_cast<float>(std::sin(t * 1.3))};
}

}  // namespace phonglab
