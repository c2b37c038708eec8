// The shading models and lighting spaces of the chapter, with their command-line names.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace phonglab {

// Where the lighting equation is evaluated and which normal it uses.
enum class ShadingModel {
    Phong,    // per fragment, reflection vector (the chapter's fragment shader)
    Gouraud,  // per vertex, interpolated colour (exercise 4)
    Blinn,    // per fragment, half vector instead of the reflection vector
    Flat,     // per fragment, one normal per triangle from the cross product of its edges
};

// The coordinate system the lighting vectors live in (exercise 3).
enum class LightingSpace {
    World,  // the chapter's choice: FragPos = model * pos, viewer at the camera position
    View,   // everything times the view matrix, viewer at the origin
};

inline constexpr std::array<std::string_view, 4> kShadingModelNames = {"phong", "gouraud", "blinn",
                                                                       "flat"};
inline constexpr std::array<std::string_view, 2> kLightingSpaceNames = {"world", "view"};

constexpr std::string_view name(ShadingModel m) {
    return kShadingModelNames[static_cast<int>(m)];
}
constexpr std::string_view name(LightingSpace s) {
    return kLightingSpaceNames[static_cast<int>(s)];
}

std::optional<ShadingModel> parseShadingModel(std::string_view text);
std::optional<LightingSpace> parseLightingSpace(std::string_view text);

}  // namespace phonglab
