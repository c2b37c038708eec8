// The normal matrix and the angle error of leaving it out.
#include "lighting/normal_matrix.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

namespace phonglab {

glm::mat3 normalMatrix(const glm::mat4& model) {
    return glm::transpose(glm::inverse(glm::mat3(model)));
}

float maxNormalAngleErrorDegrees(const glm::mat4& model, std::span<const glm::vec3> normals) {
    const glm::mat3 plain(model);
    const glm::mat3 correct = normalMatrix(model);
    float worst = 0.0f;
    for (const glm::vec3& n : normals) {
        const glm::vec3 a = glm::normalize(plain * n);
        const glm::vec3 b = glm::normalize(correct * n);
        // acos of a clamped dot loses precision near 0; atan2 of |cross| and dot does not.
        const float angle = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
        worst = std::max(worst, glm::degrees(angle));
    }
    return worst;
}

}  // namespace phonglab
