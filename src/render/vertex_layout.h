// The vertex attributes' locations, defined here once: the C++ vertex layouts use these numbers
// and the shaders read them as #defines the renderer gives every stage (LOCATION_POSITION ...),
// so no location is written twice.
#pragma once

#include <string>
#include <vector>

namespace phonglab::location {

inline constexpr unsigned kPosition = 0;       // the chapter's aPos
inline constexpr unsigned kNormal = 1;         // the chapter's aNormal
inline constexpr unsigned kTexCoord = 2;       // the Lighting maps chapter's aTexCoords
inline constexpr unsigned kLineColor = 1;      // the overlay lines' colour, in their own layout
inline constexpr unsigned kInstanceModel = 3;  // a mat4: 3 to 6
inline constexpr unsigned kInstanceNormalMatrix = 7;  // a mat3: 7 to 9
inline constexpr unsigned kInstanceTintSign = 10;
inline constexpr unsigned kInstanceMaterial = 11;
inline constexpr unsigned kSecondCorner = 12;  // face normals: the triangle's other corners
inline constexpr unsigned kThirdCorner = 13;   // (16 locations in GL 3.3 and WebGL2)

struct Named {
    const char* define;
    unsigned location;
};
inline constexpr Named kNamed[] = {
    {"LOCATION_POSITION", kPosition},
    {"LOCATION_NORMAL", kNormal},
    {"LOCATION_TEX_COORD", kTexCoord},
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
