// The sRGB curve on the CPU: the reference of shaders/output.glsl.
#include "lighting/gamma.h"

#include <algorithm>
#include <cmath>

namespace phonglab {

float srgbEncode(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    // As the GLSL writes it: 0.0031308 is where the line and the power meet.
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

glm::vec3 encodeOutput(Gamma gamma, const glm::vec3& c) {
    if (gamma == Gamma::Linear) return c;
    return {srgbEncode(c.x), srgbEncode(c.y), srgbEncode(c.z)};
}

}  // namespace phonglab
