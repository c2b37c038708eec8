// The classic mistakes of the Basic Lighting chapter, each a variant of the equations that the
// GLSL (a define) and the CPU reference both make, so that the wrong image is exactly predicted.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace phonglab {

enum class Mistake {
    None = 0,
    NoNormalMatrix,  // normals through mat3(model)
    ReversedLight,   // L = normalize(FragPos - lightPos); a directional light's direction unnegated
    MixedSpaces,     // FragPos and the normal in view space, lightPos and viewPos in world space
    NoClamp,         // N.L without max(., 0) in the diffuse term
    Unnormalized,    // N and L used as they are, without normalize() (V stays normalized)
    ReflectSign,     // reflect(L, N) instead of reflect(-L, N)
    ViewReversed,    // V = normalize(FragPos - viewPos)
    ViewPosOrigin,   // viewPos never set: (0, 0, 0) in the lighting space
};

// What a mistake needs to show at all, so that an exercise without it is not asked to: a
// specular term, the reflect() of Phong's specular (Blinn has none), a viewer off the origin
// (view space puts the camera there anyway).
enum MistakeNeeds : unsigned {
    kNeedsNothing = 0,
    kNeedsSpecular = 1u << 0,
    kNeedsReflect = 1u << 1,
    kNeedsWorldViewer = 1u << 2,
};

struct MistakeInfo {
    std::string_view name;
    std::string_view meaning;
    unsigned needs = kNeedsNothing;  // MistakeNeeds bits
};
inline constexpr std::array<MistakeInfo, 9> kMistakes = {{
    {"none", "the chapter's equations"},
    {"no-normal-matrix", "normals through mat3(model): wrong under non-uniform scale"},
    {"reversed-light", "L = normalize(FragPos - lightPos): lit from behind"},
    {"mixed-spaces", "FragPos and the normal in view space, lightPos and viewPos in world space"},
    {"no-clamp", "N.L without max(., 0): the far side darkens below the ambient"},
    {"unnormalized", "N and L not normalized: brightness depends on distance and interpolation"},
    {"reflect-sign", "reflect(L, N) instead of reflect(-L, N): the highlight moves away",
     kNeedsSpecular | kNeedsReflect},
    {"view-reversed", "V = normalize(FragPos - viewPos): the highlight faces the wrong way",
     kNeedsSpecular},
    {"view-pos-origin", "viewPos left at (0, 0, 0): the highlight is seen from the origin",
     kNeedsSpecular | kNeedsWorldViewer},
}};
// The names alone, made from the table (the schema's choices, the shaders' defines).
inline constexpr std::array<std::string_view, kMistakes.size()> kMistakeNames = [] {
    std::array<std::string_view, kMistakes.size()> names{};
    for (std::size_t i = 0; i < kMistakes.size(); ++i) names[i] = kMistakes[i].name;
    return names;
}();

}  // namespace phonglab
