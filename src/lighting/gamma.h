// The output's encoding: linear (the chapter's: the shader's colour is the pixel) or sRGB (the
// exact sRGB curve applied to the final colour, as an sRGB framebuffer does), the same in GLSL
// (shaders/output.glsl) and in the CPU reference.
#pragma once

#include <array>
#include <string_view>

#include <glm/vec3.hpp>

namespace phonglab {

enum class Gamma { Linear = 0, Srgb = 1 };
inline constexpr std::array<std::string_view, 2> kGammaNames = {"linear", "srgb"};

// The sRGB transfer function (IEC 61966-2-1) of one channel in [0, 1]: a line near black, a
// 1/2.4 power above; outside [0, 1] the value is clamped first, as the framebuffer clamps.
float srgbEncode(float linear);

// The pixel's colour for a final colour `c`: `c` itself, or each channel sRGB-encoded.
glm::vec3 encodeOutput(Gamma gamma, const glm::vec3& c);

}  // namespace phonglab
