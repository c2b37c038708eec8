// Sampling the lobes with the same specularPower and reflectVector as the lighting terms.
#include "lighting/lobe.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "lighting/light_terms.h"

namespace phonglab {

float specularLobe(const glm::vec3& N, const glm::vec3& L, const glm::vec3& d, float shininess,
                   bool blinn) {
    const float base =
        blinn ? glm::dot(N, glm::normalize(L + d)) : glm::dot(reflectVector(-L, N), d);
    return specularPower(base, shininess);
}

Lobe lobeAt(const glm::vec3& N, const glm::vec3& L, const glm::vec3& V, float shininess, bool blinn,
            int samples) {
    // T: across N towards L; any perpendicular when L is along N.
    glm::vec3 across = L - glm::dot(L, N) * N;
    if (glm::length(across) < 1e-6f) {
        across = glm::cross(N, std::abs(N.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
    }
    const glm::vec3 T = glm::normalize(across);
    Lobe out;
    constexpr float kHalfPi = 1.57079632679f;
    for (int i = 0; i < samples; ++i) {
        const float a =
            -kHalfPi + 2.0f * kHalfPi * static_cast<float>(i) / static_cast<float>(samples - 1);
        const glm::vec3 d = std::cos(a) * N + std::sin(a) * T;
        out.anglesRadians.push_back(a);
        out.diffuse.push_back(std::max(glm::dot(N, d), 0.0f));
        out.specular.push_back(specularLobe(N, L, d, shininess, blinn));
    }
    out.lightAngle = std::atan2(glm::dot(L, T), glm::dot(L, N));
    out.viewAngle = std::atan2(glm::dot(V, T), glm::dot(V, N));
    out.specularAtView = specularLobe(N, L, V, shininess, blinn);
    return out;
}

}  // namespace phonglab
