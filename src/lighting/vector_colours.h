// One colour per vector of the model, everywhere it is drawn: the inspect arrows, the lobe plots
// (the panel's and explain --lobe's), the labels at the arrows' tips. The specular lobe is drawn
// in a colour of its own, so that V's dot on it stays white.
#pragma once

#include <array>

#include <glm/vec3.hpp>

namespace phonglab {

enum class ModelVector { N, L, V, R, H };
struct VectorColour {
    ModelVector vector;
    char label;
    glm::vec3 rgb;  // 0..1
};
// Whole steps of 255, so that every target and image stores them exactly.
constexpr glm::vec3 rgb255(float r, float g, float b) {
    return {r / 255.0f, g / 255.0f, b / 255.0f};
}
inline constexpr std::array<VectorColour, 5> kVectorColours = {{
    {ModelVector::N, 'N', rgb255(80, 120, 255)},   // blue
    {ModelVector::L, 'L', rgb255(255, 230, 30)},   // yellow
    {ModelVector::V, 'V', rgb255(255, 255, 255)},  // white
    {ModelVector::R, 'R', rgb255(255, 64, 51)},    // red
    {ModelVector::H, 'H', rgb255(40, 230, 64)},    // green
}};
inline constexpr glm::vec3 kSpecularLobeColour = rgb255(255, 158, 64);  // orange
inline constexpr glm::vec3 kDiffuseLobeColour = rgb255(140, 140, 140);  // grey

constexpr glm::vec3 vectorColour(ModelVector v) {
    return kVectorColours[static_cast<std::size_t>(v)].rgb;
}

}  // namespace phonglab
