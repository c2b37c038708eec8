// The vertex attributes' locations, defined here once: the C++ vertex layouts use these numbers
// and the shaders read them as #defines the renderer gives every stage (LOCATION_POSITION ...),
// so no location is written twice.
#pragma once

#include <string>
#include <vector>

namespace phonglab::location {

inline constexpr unsigned kPosition = 0;       // the chapter's aPos
inline constexpr unsigned kNormal = 1;         // the chapter's aNormal
inline constexpr unsigned kLineColor = 1;      // the overlay lines' colour, in their own layout
inline constexpr unsigned kInstanceModel = 2;  // a mat4: 2 to 5
inline constexpr unsigned kInstanceNormalMatrix = 6;  // a mat3: 6 to 8
inline constexpr unsigned kInstanceTintSign = 9;
inline constexpr unsigned kInstanceMaterial = 10;
inline constexpr unsigned kSecondCorner = 11;  // face normals: the triangle's other corners
inline constexpr unsigned kThirdCorner = 12;

struct Named {
    const char* define;
    unsigned location;
};
inline constexpr Named kNamed[] = {
    {"LOCATION_POSITION", kPosition},
    {"LOCATION_NORMAL", kNormal},
    {"LOCATION_LINE_COLOR", kLineColor},
    {"LOCATION_INSTANCE_MODEL", kInstanceModel},
    {"LOCATION_INSTANCE_NORMAL_MATRIX", kInstanceNormalMatrix},
    {"LOCATION_INSTANCE_TINT_SIGN", kInstanceTintSign},
    {"LOCATION_INSTANCE_MATERIAL", kInstanceMaterial},
    {"LOCATION_SECOND_CORNER", kSecondCorner},
    {"LOCATION_THIRD_CORNER", kThirdCorner},
};

// "LOCATION_POSITION 0", ...: the #defines of every shader stage.
inline std::vector<std::string> defines() {
    std::vector<std::string> out;
    for (const Named& n : kNamed)
        out.push_back(std::string(n.define) + " " + std::to_string(n.location));
    return out;
}

}  // namespace phonglab::location
