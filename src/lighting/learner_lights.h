// The chapters' light structs as a learner's program declares them (`uniform Light light;`,
// Multiple lights' dirLight, pointLights[i] and spotLight), and which of a scene's lights each
// one is: the learner's program is set by it, the line analysis follows a helper's light by it,
// and the panels name each light by it.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "lighting/light_terms.h"

namespace phonglab {

// The chapters' `uniform Light light;` (light 0, whatever its kind) and Multiple lights'
// `uniform DirLight dirLight;`, `uniform PointLight pointLights[NR_POINT_LIGHTS];` and `uniform
// SpotLight spotLight;`: the first (the i-th) of the scene's lights of that kind.
struct LearnerLightStruct {
    const char* name;
    bool anyKind;    // light: light 0 whatever its kind
    LightKind kind;  // else the kind it is of
    int count;       // 1: a struct; more: an array of that many at most (name[i].member)
};
inline constexpr int kLearnerPointLights = 8;  // a scene's most lights
inline constexpr LearnerLightStruct kLearnerLightStructs[] = {
    {"light", true, LightKind::Point, 1},
    {"dirLight", false, LightKind::Directional, 1},
    {"pointLights", false, LightKind::Point, kLearnerPointLights},
    {"spotLight", false, LightKind::Spot, 1},
};

// The light a struct's element is set from (its index among the scene's lights, of these
// kinds); none: the scene has none.
std::optional<std::size_t> learnerLightIndex(const LearnerLightStruct& s, int element,
                                             std::span<const LightKind> kinds);
// The struct of that name; null: none.
const LearnerLightStruct* learnerLightStruct(std::string_view name);
// What Multiple lights' program calls light i of a scene of these kinds: "dirLight",
// "pointLights[2]", "spotLight"; "light" for a scene of one light.
std::string learnerLightName(std::span<const LightKind> kinds, std::size_t i);

}  // namespace phonglab
