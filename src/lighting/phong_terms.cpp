// The Phong lighting terms on the CPU: the reference the GLSL versions are checked against.
#include "lighting/phong_terms.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace phonglab {

namespace {
// GLSL's pow(x, y) is undefined for x == 0 and y <= 0; shininess is validated to be > 0, and
// std::pow(0, y > 0) is 0 like every GL driver's, so no special case is needed here.
float specularPower(float cosine, float shininess) {
    return std::pow(std::max(cosine, 0.0f), shininess);
}
bool guardBlocks(const PhongParams& p, const ShadingVectors& v) {
    return p.specularGuard && glm::dot(v.normal, v.toLight) <= 0.0f;
}
}  // namespace

float ambientFactor(const PhongParams& p) {
    return p.ambientStrength;
}

float diffuseFactor(const PhongParams& p, const ShadingVectors& v) {
    return p.diffuseStrength * std::max(glm::dot(v.normal, v.toLight), 0.0f);
}

glm::vec3 reflectVector(const glm::vec3& incident, const glm::vec3& normal) {
    return incident - 2.0f * glm::dot(normal, incident) * normal;
}

float phongSpecularFactor(const PhongParams& p, const ShadingVectors& v) {
    if (guardBlocks(p, v)) return 0.0f;
    const glm::vec3 reflected = reflectVector(-v.toLight, v.normal);
    return p.specularStrength * specularPower(glm::dot(v.toViewer, reflected), p.shininess);
}

float blinnSpecularFactor(const PhongParams& p, const ShadingVectors& v) {
    if (guardBlocks(p, v)) return 0.0f;
    const glm::vec3 halfway = glm::normalize(v.toLight + v.toViewer);
    return p.specularStrength * specularPower(glm::dot(v.normal, halfway), p.shininess);
}

glm::vec3 lightContribution(const PhongParams& p, const ShadingVectors& v,
                            const glm::vec3& lightColor, bool useBlinn) {
    const float specular = useBlinn ? blinnSpecularFactor(p, v) : phongSpecularFactor(p, v);
    return (ambientFactor(p) + diffuseFactor(p, v) + specular) * lightColor;
}

}  // namespace phonglab
