// The matrices and vectors a frame of a Scene is lit with, in the scene's lighting space.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace phonglab {

// Both renderers light a frame from this one struct, so world and view space differ only here.
struct LightingFrame {
    glm::mat4 model{1.0f};
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    // Object space to lighting space: model (world space) or view * model (view space).
    glm::mat4 toLighting{1.0f};
    // transpose(inverse(mat3(toLighting))), or mat3(toLighting) when the scene turns it off.
    glm::mat3 normalMatrix{1.0f};
    glm::vec3 lightPos{0.0f};  // in lighting space
    glm::vec3 viewPos{0.0f};   // in lighting space: the camera (world) or the origin (view)
    glm::vec3 lightPosWorld{0.0f};
    // The light source's cube: translate(lightPosWorld) * scale(kLightCubeScale).
    glm::mat4 lightCubeModel{1.0f};
};

LightingFrame lightingFrame(const Scene& scene);

}  // namespace phonglab
