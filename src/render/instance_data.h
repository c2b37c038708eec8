// The C++ side of shaders/instance.glsl: one instance's attributes, their locations and offsets
// written once, and their filling from a LightingFrame's objects and light cubes.
#pragma once

#include <array>
#include <cstddef>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "render/vertex_layout.h"
#include "scene/lighting_frame.h"

namespace phonglab {

// Tightly packed floats (132 bytes): one contiguous array of these is uploaded a frame.
struct InstanceData {
    glm::mat4 model;
    glm::mat3 normalMatrix;
    glm::vec4 colorAmbient;  // material colour, ambient strength
    glm::vec4 terms;         // diffuse, specular, shininess, faceSign (-1 when mirrored)
};
static_assert(offsetof(InstanceData, model) == 0 && offsetof(InstanceData, normalMatrix) == 64);
static_assert(offsetof(InstanceData, colorAmbient) == 100 && offsetof(InstanceData, terms) == 116);
static_assert(sizeof(InstanceData) == 132);

// One vertex attribute of the instance: a column of a matrix or a vec4.
struct InstanceAttribute {
    unsigned location;
    int components;
    std::size_t offset;
};
inline constexpr std::array<InstanceAttribute, 9> kInstanceAttributes = {{
    {location::kInstanceModel, 4, offsetof(InstanceData, model)},
    {location::kInstanceModel + 1, 4, offsetof(InstanceData, model) + 16},
    {location::kInstanceModel + 2, 4, offsetof(InstanceData, model) + 32},
    {location::kInstanceModel + 3, 4, offsetof(InstanceData, model) + 48},
    {location::kInstanceNormalMatrix, 3, offsetof(InstanceData, normalMatrix)},
    {location::kInstanceNormalMatrix + 1, 3, offsetof(InstanceData, normalMatrix) + 12},
    {location::kInstanceNormalMatrix + 2, 3, offsetof(InstanceData, normalMatrix) + 24},
    {location::kInstanceColorAmbient, 4, offsetof(InstanceData, colorAmbient)},
    {location::kInstanceTerms, 4, offsetof(InstanceData, terms)},
}};

inline InstanceData instanceData(const ObjectFrame& o) {
    const Material& m = o.material;
    return {o.model, o.normalMatrix, glm::vec4(m.color, m.ambient),
            glm::vec4(m.diffuse, m.specular, m.shininess, o.mirrored ? -1.0f : 1.0f)};
}

// A light cube: its colour is the material's.
inline InstanceData instanceData(const LightCubeFrame& c) {
    return {c.model, glm::mat3(1.0f), glm::vec4(c.color, 0.0f), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)};
}

}  // namespace phonglab
