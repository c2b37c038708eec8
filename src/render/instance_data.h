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

// Tightly packed floats (120 bytes): one contiguous array of these is uploaded a frame. The
// material itself is in the material block (render/uniform_blocks.h), named here by index, so
// a material parameter adds nothing to an instance.
struct InstanceData {
    glm::mat4 model;
    glm::mat3 normalMatrix;
    glm::vec4 tintSign;  // the material colour's tint, the face sign (-1 when mirrored); a
                         // light cube: its colour
    float material;      // the index into the material block, exact as a float below 2^24
};
static_assert(offsetof(InstanceData, model) == 0 && offsetof(InstanceData, normalMatrix) == 64);
static_assert(offsetof(InstanceData, tintSign) == 100 && offsetof(InstanceData, material) == 116);
static_assert(sizeof(InstanceData) == 120);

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
    {location::kInstanceTintSign, 4, offsetof(InstanceData, tintSign)},
    {location::kInstanceMaterial, 1, offsetof(InstanceData, material)},
}};

inline InstanceData instanceData(const ObjectFrame& o) {
    return {o.model, o.normalMatrix, glm::vec4(o.tint, o.mirrored ? -1.0f : 1.0f),
            static_cast<float>(o.materialIndex)};
}

// A light cube: unlit, its colour where an object's tint is.
inline InstanceData instanceData(const LightCubeFrame& c) {
    return {c.model, glm::mat3(1.0f), glm::vec4(c.color, 1.0f), 0.0f};
}

}  // namespace phonglab
