// The lighting terms of one light at one point, as data; shaders/lighting.glsl (the functions
// and LightTerms) and shaders/light_types.glsl (the other structs) mirror them name for name.
#pragma once

#include <array>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lighting/light_fields.h"
#include "lighting/material_fields.h"
#include "lighting/mistake.h"

namespace phonglab {

// The light casters of the chapters after Basic Lighting.
enum class LightKind { Point = 0, Directional = 1, Spot = 2 };
inline constexpr std::array<std::string_view, 3> kLightKindNames = {"point", "directional", "spot"};

// What dims a positioned light's ambient term, as each chapter has it: the attenuation (Light
// casters' point light and soft spot, 5.2 and 5.4; phonglab's default), nothing (the hard spot
// of 5.3, whose ambient is the same inside and outside the cone), or the attenuation and the
// cone's intensity (Multiple lights' spot light).
enum class AmbientFalloff { Attenuated = 0, None = 1, AttenuatedAndCone = 2 };
inline constexpr std::array<std::string_view, 3> kAmbientFalloffNames = {"attenuated", "none",
                                                                         "attenuated-and-cone"};

// What each kind has, in LightKind's order: the one table a light parameter's kinds come from
// (a mask, a bit per kind), so that a new kind is a row here and not a bit edited in four places.
struct LightKindTraits {
    bool positioned;  // a position (and so attenuation and a light cube)
    bool aimed;       // a direction
    bool cone;        // a cutoff
};
inline constexpr std::array<LightKindTraits, kLightKindNames.size()> kLightKindTraits = {{
    {true, false, false},  // point
    {false, true, false},  // directional
    {true, true, true},    // spot
}};

// The kinds whose traits satisfy `has`, as a mask; kAllLightKinds every kind.
template <typename Has>
constexpr unsigned lightKindMask(Has has) {
    unsigned mask = 0;
    for (std::size_t k = 0; k < kLightKindTraits.size(); ++k) {
        if (has(kLightKindTraits[k])) mask |= 1u << k;
    }
    return mask;
}
inline constexpr unsigned kAllLightKinds = (1u << kLightKindNames.size()) - 1u;
// The kinds of `mask` for messages and help: "point, directional or spot".
std::string lightKindList(unsigned mask = kAllLightKinds);

// The types of the members the programs read.
enum class FieldType : std::uint8_t { Int, Float, Vec3 };
// The C++ type of a field: FieldValue<FieldType::Vec3> is glm::vec3.
template <FieldType>
struct FieldValueOf;
template <>
struct FieldValueOf<FieldType::Int> {
    using type = std::int32_t;
};
template <>
struct FieldValueOf<FieldType::Float> {
    using type = float;
};
template <>
struct FieldValueOf<FieldType::Vec3> {
    using type = glm::vec3;
};
template <FieldType T>
using FieldValue = typename FieldValueOf<T>::type;
// A member made from a row of light_fields.h or material_fields.h.
#define PHONGLAB_FIELD_MEMBER(name, type, init, ...) \
    FieldValue<FieldType::type> name = FieldValue<FieldType::type> init;

// The surface as the equations see it: the colour, the strengths and exponent of exercise 2,
// and the colour each term multiplies at the end. A term the scene gives as a strength s has
// strength s and the object colour (the Basic Lighting chapter's ambientStrength * objectColor);
// one given as a colour C (the Materials chapter's material.ambient) has strength 1 and C
// (scene/material_spec.h resolves them). Each colour beside a float: 64 std140 bytes.
struct Material {
    glm::vec3 color{1.0f, 0.5f, 0.31f};
    float ambient = 0.5f;
    glm::vec3 ambientColor{1.0f, 0.5f, 0.31f};
    float diffuse = 1.0f;
    glm::vec3 diffuseColor{1.0f, 0.5f, 0.31f};
    float specular = 0.5f;
    glm::vec3 specularColor{1.0f, 0.5f, 0.31f};
    PHONGLAB_MATERIAL_FIELDS(PHONGLAB_FIELD_MEMBER)  // shininess, ...: as the scene has them
    friend bool operator==(const Material&, const Material&) = default;
};

// A member of a struct the programs read (Material, LightSource): its name, in C++ and GLSL, its
// type and its offset in the C++ struct.
struct ShaderField {
    const char* name;
    FieldType type;
    std::size_t offset;
};
// Material's members listed once: the GLSL struct (MATERIAL_FIELDS, render/shader_constants)
// and its std140 copy in the material block (render/uniform_blocks) are made from this table. A
// number the scene holds as the equations read it is a row of material_fields.h, which adds it
// here and everywhere else.
inline constexpr ShaderField kMaterialFields[] = {
    {"color", FieldType::Vec3, offsetof(Material, color)},
    {"ambient", FieldType::Float, offsetof(Material, ambient)},
    {"ambientColor", FieldType::Vec3, offsetof(Material, ambientColor)},
    {"diffuse", FieldType::Float, offsetof(Material, diffuse)},
    {"diffuseColor", FieldType::Vec3, offsetof(Material, diffuseColor)},
    {"specular", FieldType::Float, offsetof(Material, specular)},
    {"specularColor", FieldType::Vec3, offsetof(Material, specularColor)},
#define PHONGLAB_MATERIAL_FIELD_ROW(name, type, ...) \
    {#name, FieldType::type, offsetof(Material, name)},
    PHONGLAB_MATERIAL_FIELDS(PHONGLAB_MATERIAL_FIELD_ROW)
#undef PHONGLAB_MATERIAL_FIELD_ROW
};
constexpr std::size_t fieldSize(FieldType t) {
    return t == FieldType::Vec3 ? 3 * sizeof(float) : sizeof(float);
}
// The type as GLSL spells it.
constexpr const char* glslType(FieldType t) {
    return t == FieldType::Int ? "int" : t == FieldType::Vec3 ? "vec3" : "float";
}
// Whether the rows cover their struct byte for byte from 0 to `end`, in order: with the size of
// the struct (or where its C++-only members start), a member without its row fails to compile.
template <std::size_t N>
constexpr bool fieldsTile(const ShaderField (&fields)[N], std::size_t end) {
    std::size_t at = 0;
    for (const ShaderField& f : fields) {
        if (f.offset != at) return false;
        at += fieldSize(f.type);
    }
    return at == end;
}
static_assert(fieldsTile(kMaterialFields, sizeof(Material)),
              "a Material member without its kMaterialFields row");

// One light as the equations see it: position and direction already in the lighting space,
// the spot's cutoffs already as cosines.
struct LightSource {
    LightKind kind = LightKind::Point;
    float cosInner = 1.0f;
    float cosOuter = 0.0f;
    AmbientFalloff ambientFalloff = AmbientFalloff::Attenuated;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // where the light shines (directional, spot)
    // Each term's colour: the light's own colour unless the scene gives the term one.
    glm::vec3 ambient{1.0f}, diffuse{1.0f}, specular{1.0f};
    PHONGLAB_LIGHT_FIELDS(PHONGLAB_FIELD_MEMBER)  // color, attenuation, ...: as the scene has them
    // Whether any term has a colour of its own: the contribution is then the three terms'
    // sum, else (the default, exact as before) their factors' sum times the one colour. The C++
    // side's alone (after the rows below): a program knows it from its key.
    bool termColours = false;
};

// LightSource's members as the programs read them, listed once: the GLSL struct (LIGHT_FIELDS,
// render/shader_constants), its std140 layout in the frame block's lights[] and the block's
// filling (render/uniform_blocks) are made from this table. A member the scene holds as the
// equations read it is a row of light_fields.h, which adds it here and everywhere else.
inline constexpr ShaderField kLightFields[] = {
    {"kind", FieldType::Int, offsetof(LightSource, kind)},
    {"cosInner", FieldType::Float, offsetof(LightSource, cosInner)},
    {"cosOuter", FieldType::Float, offsetof(LightSource, cosOuter)},
    {"ambientFalloff", FieldType::Int, offsetof(LightSource, ambientFalloff)},
    {"position", FieldType::Vec3, offsetof(LightSource, position)},
    {"direction", FieldType::Vec3, offsetof(LightSource, direction)},
    {"ambient", FieldType::Vec3, offsetof(LightSource, ambient)},
    {"diffuse", FieldType::Vec3, offsetof(LightSource, diffuse)},
    {"specular", FieldType::Vec3, offsetof(LightSource, specular)},
#define PHONGLAB_LIGHT_FIELD_ROW(name, type, ...) \
    {#name, FieldType::type, offsetof(LightSource, name)},
    PHONGLAB_LIGHT_FIELDS(PHONGLAB_LIGHT_FIELD_ROW)
#undef PHONGLAB_LIGHT_FIELD_ROW
};
static_assert(sizeof(LightKind) == sizeof(std::int32_t), "a light's kind is a GLSL int");
static_assert(sizeof(AmbientFalloff) == sizeof(std::int32_t), "an ambient falloff is a GLSL int");
// Up to termColours, the C++ side's alone.
static_assert(fieldsTile(kLightFields, offsetof(LightSource, termColours)),
              "a LightSource member without its kLightFields row");

// The members of LearnOpenGL's light structs as phonglab sets them in the learner's program
// (the Materials chapter's `Light light;`; Light casters' and Multiple lights' too): each from
// a kLightFields field, whole or one component of it, so that the learner's names come from the
// same description as the equations' (render/learner_program reads this list).
struct LearnerLightMember {
    const char* name;    // the struct's member: light.NAME
    const char* field;   // a kLightFields row's name
    int component = -1;  // -1: the whole field; else that component of a vec3
};
inline constexpr LearnerLightMember kLearnerLightMembers[] = {
    {"position", "position"},
    {"direction", "direction"},
    {"ambient", "ambient"},
    {"diffuse", "diffuse"},
    {"specular", "specular"},
    {"constant", "attenuation", 0},  // the chapter's attenuation, term by term
    {"linear", "attenuation", 1},
    {"quadratic", "attenuation", 2},
    {"cutOff", "cosInner"},  // the cosines, as the chapter passes glm::cos(glm::radians(12.5f))
    {"outerCutOff", "cosOuter"},
};
// The kLightFields row a member is made from.
constexpr const ShaderField& learnerMemberField(const LearnerLightMember& m) {
    for (const ShaderField& f : kLightFields) {
        if (std::string_view(f.name) == m.field) return f;
    }
    return kLightFields[0];
}
constexpr bool learnerMembersNameFields() {
    for (const LearnerLightMember& m : kLearnerLightMembers) {
        const ShaderField& f = learnerMemberField(m);
        if (std::string_view(f.name) != m.field) return false;
        if (m.component >= 0 && f.type != FieldType::Vec3) return false;
    }
    return true;
}
static_assert(learnerMembersNameFields(), "a learner light member without its kLightFields field");

// The switches that change the equations themselves rather than their inputs.
struct ShadingRules {
    bool blinn = false;  // specular from N.H (half vector) instead of R.V
    // The chapter's formula lets a highlight appear on a face turned away from the light
    // (N.L <= 0 but R.V > 0). The guard zeroes specular there; off restores the chapter exactly.
    bool specularGuard = true;
    // The equation-level mistakes (reversed-light, no-clamp, unnormalized, reflect-sign,
    // view-reversed) change lightTerms; the others change the LightingFrame.
    Mistake mistake = Mistake::None;
    friend auto operator<=>(const ShadingRules&, const ShadingRules&) = default;
};

// Everything one light does at one point. The factors are the scalars the colour is made of,
// before the attenuation; the contributions are factor * attenuation * light colour, before the
// material colour multiplies their sum over the lights.
struct LightTerms {
    glm::vec3 N;  // unit normal
    glm::vec3 L;  // unit vector towards the light
    glm::vec3 V;  // unit vector towards the viewer
    glm::vec3 R;  // reflect(-L, N)
    glm::vec3 H;  // normalize(L + V)
    float NdotL;
    float RdotV;
    float NdotH;
    float distance;       // to the light; 0 for a directional light
    float attenuation;    // 1 / (c + l d + q d^2); 1 for a directional light
    float spotIntensity;  // the soft cone's factor; 1 unless a spot light
    // What scales the ambient term's light: the attenuation unless the light's ambient falloff
    // says otherwise.
    float ambientAttenuation;
    float ambientFactor;
    float diffuseFactor;
    float specularFactor;
    glm::vec3 ambient;
    glm::vec3 diffuse;
    glm::vec3 specular;
};

// GLSL's reflect(I, N) = I - 2 dot(N, I) N.
glm::vec3 reflectVector(const glm::vec3& incident, const glm::vec3& normal);
// 1 / (constant + linear d + quadratic d^2).
float attenuationFactor(const glm::vec3& attenuation, float distance);
// clamp((theta - cosOuter) / (cosInner - cosOuter), 0, 1), theta = dot(L, normalize(-direction)).
float spotIntensity(const LightSource& light, const glm::vec3& toLight);
// max(cosine, 0)^shininess.
float specularPower(float cosine, float shininess);
// All the terms of `light` at fragPos with the (not yet normalized) normal, seen from viewPos.
LightTerms lightTerms(const LightSource& light, const Material& material, const glm::vec3& fragPos,
                      const glm::vec3& normal, const glm::vec3& viewPos, const ShadingRules& rules);
// (ambient + diffuse + specular factors) * attenuation * light colour: what the light adds.
glm::vec3 lightContribution(const LightTerms& t, const glm::vec3& lightColor);

// The terms by number, for float render targets that carry one term each: a scalar is (v, 0, 0),
// a vector (x, y, z). shaders/lighting.glsl's termValue numbers them the same way.
enum class Term {
    N,
    L,
    V,
    R,
    H,
    NdotL,
    RdotV,
    NdotH,
    Distance,
    Attenuation,
    SpotIntensity,
    Ambient,
    Diffuse,
    Specular,
    Contribution
};
inline constexpr std::array<std::string_view, 15> kTermNames = {"N",
                                                                "L",
                                                                "V",
                                                                "R",
                                                                "H",
                                                                "NdotL",
                                                                "RdotV",
                                                                "NdotH",
                                                                "distance",
                                                                "attenuation",
                                                                "spot_intensity",
                                                                "ambient",
                                                                "diffuse",
                                                                "specular",
                                                                "contribution"};
// `termColours`: the light gives a term a colour of its own (LightSource::termColours), so its
// contribution is the three terms' sum, not the factors' sum times the one colour.
glm::vec3 termValue(const LightTerms& t, const glm::vec3& lightColor, bool termColours, Term term);

}  // namespace phonglab
