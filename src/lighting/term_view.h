// Term views: what an image shows instead of the lit colour (one term, a dot product, the
// normals, or where the colour clips), computed the same way in C++ and in shaders/lighting.glsl.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lighting/light_terms.h"

namespace phonglab {

enum class TermView {
    Lit = 0,
    Ambient,
    Diffuse,
    Specular,
    NDotL,
    SpecBase,
    Normals,
    Clip,
    Uv,
    DiffuseMap,
    SpecularMap,
    Emission
};

struct TermViewInfo {
    std::string_view name;
    std::string_view meaning;
};
inline constexpr std::array<TermViewInfo, 12> kTermViews = {{
    {"lit", "the lit colour"},
    {"ambient", "the ambient contributions alone, times the material's ambient colour"},
    {"diffuse", "the diffuse contributions alone, times the material's diffuse colour"},
    {"specular", "the specular contributions alone, times the material's specular colour"},
    {"n-dot-l", "grey max(N.L, 0) of light 0, before any strength"},
    {"spec-base", "grey max(R.V, 0) (phong) or max(N.H, 0) (blinn) of light 0, before the power"},
    {"normals", "the unit normal in world space as N * 0.5 + 0.5"},
    {"clip", "the lit colour, magenta where it exceeds 1 in any channel"},
    {"uv", "the texture coordinates as red and green, each fract(u) and fract(v) (GL_REPEAT's)"},
    {"diffuse-map", "the diffuse term's colour: the diffuse map's texel (the colour without one)"},
    {"specular-map",
     "the specular term's colour: the specular map's texel (the colour without one)"},
    {"emission", "the emission map's texel, added to the lit colour (black without one)"},
}};
// The names alone, made from the table (the schema's choices, the shaders' defines).
inline constexpr std::array<std::string_view, kTermViews.size()> kTermViewNames = [] {
    std::array<std::string_view, kTermViews.size()> names{};
    for (std::size_t i = 0; i < kTermViews.size(); ++i) names[i] = kTermViews[i].name;
    return names;
}();

// What the lights did at one point, summed, plus light 0's scalars: a view is made from these.
struct ViewSums {
    glm::vec3 ambient{0.0f};  // the lights' ambient contributions (attenuation and colour in)
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
    glm::vec3 lit{0.0f};     // the sum of the lights' contributions, as the lit colour sums it
    float nDotL0 = 0.0f;     // light 0's N.L
    float specBase0 = 0.0f;  // light 0's R.V or N.H
    glm::vec3 N{0.0f};       // the unit normal, in the lighting space
    // The emission map's texel: added once to the lit colour, not per light.
    glm::vec3 emission{0.0f};
    glm::vec2 uv{0.0f};  // the texture coordinates (the uv view)
};

// Adds one light's terms (light 0 first) to the sums.
// `termColours`: the light gives a term a colour of its own (LightSource::termColours).
void addToViewSums(ViewSums& sums, const LightTerms& t, const glm::vec3& lightColor,
                   bool termColours, bool first, const ShadingRules& rules);

// The lit colour, or magenta (1, 0, 1) where it exceeds 1 in any channel.
glm::vec3 clipView(const glm::vec3& lit);

// The lit colour: the lights' sum times the object colour (the Basic Lighting chapter's), or,
// with `materialTermColours`, each term's sum times its own colour (the Materials chapter's
// ambient * material.ambient + ...), the scene's switch for every material (LightingFrame).
glm::vec3 litColor(const ViewSums& sums, const Material& m, bool materialTermColours);

// The view's colour before the framebuffer clamps it. `normalToWorld` takes a lighting-space
// normal to world space (the identity in world space).
glm::vec3 viewColor(TermView view, const ViewSums& sums, const Material& m,
                    bool materialTermColours, const glm::mat3& normalToWorld);

}  // namespace phonglab
