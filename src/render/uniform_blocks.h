// The C++ side of shaders/blocks.glsl: std140 structs whose every offset is checked here at
// compile time, and their filling from a LightingFrame.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/lighting_frame.h"

namespace phonglab::std140 {

// std140 gives a vec3 16-byte alignment and a mat3 three vec4 columns.
struct Mat3 {
    glm::vec4 columns[3];
};

struct LightSource {
    std::int32_t kind;
    float cosInner;
    float cosOuter;
    float pad0;
    glm::vec3 position;
    float pad1;
    glm::vec3 direction;
    float pad2;
    glm::vec3 color;
    float pad3;
    glm::vec3 attenuation;
    float pad4;
};
static_assert(offsetof(LightSource, kind) == 0 && offsetof(LightSource, cosInner) == 4);
static_assert(offsetof(LightSource, cosOuter) == 8 && offsetof(LightSource, position) == 16);
static_assert(offsetof(LightSource, direction) == 32 && offsetof(LightSource, color) == 48);
static_assert(offsetof(LightSource, attenuation) == 64 && sizeof(LightSource) == 80);

inline constexpr int kMaxLights = 8;  // MAX_LIGHTS in blocks.glsl
static_assert(kMaxLights == static_cast<int>(phonglab::kMaxLights));

struct FrameBlock {
    glm::mat4 view;
    glm::mat4 projection;
    Mat3 normalToWorld;
    glm::vec3 viewPos;
    std::int32_t lightCount;
    LightSource lights[kMaxLights];
    std::int32_t ledgerPage;
    std::int32_t pad1[3];
};
static_assert(offsetof(FrameBlock, view) == 0 && offsetof(FrameBlock, projection) == 64);
static_assert(offsetof(FrameBlock, normalToWorld) == 128 && offsetof(FrameBlock, viewPos) == 176);
static_assert(offsetof(FrameBlock, lightCount) == 188 && offsetof(FrameBlock, lights) == 192);
static_assert(offsetof(FrameBlock, ledgerPage) == 832 && sizeof(FrameBlock) == 848);

// Binding points, one per block.
inline constexpr unsigned kFrameBinding = 0;

FrameBlock frameBlock(const LightingFrame& f);

}  // namespace phonglab::std140
