// The lighting terms on the CPU: the reference the GLSL versions are checked against.
#include "lighting/light_terms.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

namespace phonglab {

glm::vec3 reflectVector(const glm::vec3& incident, const glm::vec3& normal) {
    return incident - 2.0f * glm::dot(normal, incident) * normal;
}

float attenuationFactor(const glm::vec3& a, float distance) {
    // No falloff is 1 exactly, as the formula gives it; said first, so that a shader whose
    // light has none as a constant folds the distance away (0 * d is not 0 to a compiler).
    if (a == glm::vec3(1.0f, 0.0f, 0.0f)) return 1.0f;
    return 1.0f / (a.x + a.y * distance + a.z * (distance * distance));
}

float spotIntensity(const LightSource& light, const glm::vec3& toLight) {
    const float theta = glm::dot(toLight, glm::normalize(-light.direction));
    // A hard edge (the two cut-offs the same): lit inside, as the chapter's theta > cutOff.
    if (light.cosInner == light.cosOuter) return theta > light.cosOuter ? 1.0f : 0.0f;
    return std::clamp((theta - light.cosOuter) / (light.cosInner - light.cosOuter), 0.0f, 1.0f);
}

// GLSL's pow(x, y) is undefined for x == 0 and y <= 0; shininess is validated to be > 0, and
// std::pow(0, y > 0) is 0 like every GL driver's, so no special case is needed here.
std::string lightKindList(unsigned mask) {
    std::vector<std::string_view> names;
    for (std::size_t k = 0; k < kLightKindNames.size(); ++k) {
        if ((mask >> k) & 1u) names.push_back(kLightKindNames[k]);
    }
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
        out += names[i];
    }
    return out;
}

float specularPower(float cosine, float shininess) {
    return std::pow(std::max(cosine, 0.0f), shininess);
}

LightTerms lightTerms(const LightSource& light, const Material& m, const glm::vec3& fragPos,
                      const glm::vec3& normal, const glm::vec3& viewPos,
                      const ShadingRules& rules) {
    LightTerms t{};
    const Mistake mistake = rules.mistake;
    const bool normalized = mistake != Mistake::Unnormalized;
    t.N = normalized ? glm::normalize(normal) : normal;
    t.V = glm::normalize(mistake == Mistake::ViewReversed ? fragPos - viewPos : viewPos - fragPos);
    const float toward = mistake == Mistake::ReversedLight ? -1.0f : 1.0f;
    if (light.kind == LightKind::Directional) {
        const glm::vec3 toLight = toward * -light.direction;
        t.L = normalized ? glm::normalize(toLight) : toLight;
        t.distance = 0.0f;
        t.attenuation = 1.0f;
    } else {
        const glm::vec3 toLight = toward * (light.position - fragPos);
        t.L = normalized ? glm::normalize(toLight) : toLight;
        t.distance = glm::length(light.position - fragPos);
        t.attenuation = attenuationFactor(light.attenuation, t.distance);
    }
    t.spotIntensity = light.kind == LightKind::Spot ? spotIntensity(light, t.L) : 1.0f;
    t.R = reflectVector(mistake == Mistake::ReflectSign ? t.L : -t.L, t.N);
    t.H = glm::normalize(t.L + t.V);
    t.NdotL = glm::dot(t.N, t.L);
    t.RdotV = glm::dot(t.R, t.V);
    t.NdotH = glm::dot(t.N, t.H);

    const bool guarded = rules.specularGuard && t.NdotL <= 0.0f;
    const float base = rules.blinn ? t.NdotH : t.RdotV;
    // As in the GLSL: the attenuation scales the colour, and each strength multiplies last.
    t.ambientFactor = m.ambient;
    const float lambert = mistake == Mistake::NoClamp ? t.NdotL : std::max(t.NdotL, 0.0f);
    t.diffuseFactor = m.diffuse * (lambert * t.spotIntensity);
    t.specularFactor =
        guarded ? 0.0f : m.specular * (specularPower(base, m.shininess) * t.spotIntensity);
    // Each term's light: its own colour (the light's one colour unless the scene gives the term
    // one) times the attenuation.
    t.ambientAttenuation = light.ambientFalloff == AmbientFalloff::None ? 1.0f
                           : light.ambientFalloff == AmbientFalloff::AttenuatedAndCone
                               ? t.attenuation * t.spotIntensity
                               : t.attenuation;
    t.ambient = t.ambientFactor * (t.ambientAttenuation * light.ambient);
    t.diffuse = t.diffuseFactor * (t.attenuation * light.diffuse);
    t.specular = t.specularFactor * (t.attenuation * light.specular);
    return t;
}

glm::vec3 lightContribution(const LightTerms& t, const glm::vec3& lightColor) {
    // The ambient dimmed otherwise than the others (a spot's, 5.3's or Multiple lights'): its
    // own product; else one sum, as the chapter writes it.
    if (t.ambientAttenuation != t.attenuation)
        return t.ambientFactor * (t.ambientAttenuation * lightColor) +
               (t.diffuseFactor + t.specularFactor) * (t.attenuation * lightColor);
    return (t.ambientFactor + t.diffuseFactor + t.specularFactor) * (t.attenuation * lightColor);
}

glm::vec3 termValue(const LightTerms& t, const glm::vec3& lightColor, bool termColours, Term term) {
    switch (term) {
        case Term::N:
            return t.N;
        case Term::L:
            return t.L;
        case Term::V:
            return t.V;
        case Term::R:
            return t.R;
        case Term::H:
            return t.H;
        case Term::NdotL:
            return {t.NdotL, 0.0f, 0.0f};
        case Term::RdotV:
            return {t.RdotV, 0.0f, 0.0f};
        case Term::NdotH:
            return {t.NdotH, 0.0f, 0.0f};
        case Term::Distance:
            return {t.distance, 0.0f, 0.0f};
        case Term::Attenuation:
            return {t.attenuation, 0.0f, 0.0f};
        case Term::SpotIntensity:
            return {t.spotIntensity, 0.0f, 0.0f};
        case Term::Ambient:
            return t.ambient;
        case Term::Diffuse:
            return t.diffuse;
        case Term::Specular:
            return t.specular;
        case Term::Contribution:
            return termColours ? t.ambient + t.diffuse + t.specular
                               : lightContribution(t, lightColor);
    }
    return {};
}

}  // namespace phonglab
