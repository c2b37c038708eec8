// The C++ side of shaders/blocks.glsl: std140 structs whose every offset is checked here at
// compile time, and their filling from a LightingFrame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lighting/light_terms.h"
#include "scene/lighting_frame.h"
#include "scene/scene_schema.h"

namespace phonglab::std140 {

// std140 gives a vec3 16-byte alignment and a mat3 three vec4 columns.
struct Mat3 {
    glm::vec4 columns[3];
};

// --- Each block's members as GLSL declares them, listed once ----------------------------------
// A GL test reads every active member of the linked programs' blocks (name, offset, type) and
// requires this list, and the list requires it: a member on one side only fails. Here, the
// list must tile its struct byte for byte, so a C++ member left out of it fails to compile.

enum class MemberType : std::uint8_t { Int, Float, Vec3, Mat3, Mat4, Struct, Padding };

struct BlockMember {
    const char* name;  // as GLSL names it; C++ padding that GLSL does not declare: ""
    std::size_t offset;
    std::size_t size;  // of one element, in bytes
    MemberType type;
    std::size_t count = 1;                 // an array's length
    const BlockMember* members = nullptr;  // MemberType::Struct: its own list
    std::size_t memberCount = 0;
};

// Whether the members, in their order, cover [0, size) with no gap or overlap, and each
// struct's members its element.
constexpr bool tiles(const BlockMember* members, std::size_t n, std::size_t size) {
    std::size_t end = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const BlockMember& m = members[i];
        if (m.offset != end) return false;
        if (m.type == MemberType::Struct && !tiles(m.members, m.memberCount, m.size)) return false;
        end = m.offset + m.size * m.count;
    }
    return end == size;
}
// --- A struct of a field table, laid out as std140 lays it out -------------------------------
// No hand-written struct: std140 places each field (a vec3 at a 16-byte boundary, a float or
// an int at 4) and rounds the struct to 16 bytes, its stride in an array; the GLSL struct is
// made from the same table (render/shader_constants), so a new field changes neither file.
template <std::size_t N>
struct StructLayout {
    BlockMember members[2 * N + 1]{};  // fields and padding
    std::size_t memberCount = 0;
    std::size_t offsets[N]{};  // each field's, in the table's order
    std::size_t size = 0;      // the stride of an array of them
};
constexpr MemberType memberType(FieldType t) {
    return t == FieldType::Int    ? MemberType::Int
           : t == FieldType::Vec3 ? MemberType::Vec3
                                  : MemberType::Float;
}
template <typename Field, std::size_t N>
constexpr StructLayout<N> std140Layout(const Field (&fields)[N]) {
    StructLayout<N> l;
    std::size_t end = 0;
    auto padTo = [&](std::size_t alignment) {
        const std::size_t to = (end + alignment - 1) / alignment * alignment;
        if (to > end) l.members[l.memberCount++] = {"", end, to - end, MemberType::Padding};
        end = to;
    };
    for (std::size_t i = 0; i < N; ++i) {
        const Field& f = fields[i];
        padTo(f.type == FieldType::Vec3 ? 16 : 4);
        l.offsets[i] = end;
        l.members[l.memberCount++] = {f.name, end, fieldSize(f.type), memberType(f.type)};
        end += fieldSize(f.type);
    }
    padTo(16);
    l.size = end;
    return l;
}
// Copies each field of `from` (a Material, a LightSource) to its place in `to`.
template <typename Field, std::size_t N>
void packFields(const Field (&fields)[N], const StructLayout<N>& layout, const void* from,
                std::byte* to) {
    const auto* bytes = static_cast<const std::byte*>(from);
    for (std::size_t i = 0; i < N; ++i) {
        std::memcpy(to + layout.offsets[i], bytes + fields[i].offset, fieldSize(fields[i].type));
    }
}

// A light as the frame block holds it (kLightFields laid out).
inline constexpr StructLayout<std::size(kLightFields)> kLightLayout = std140Layout(kLightFields);
static_assert(tiles(kLightLayout.members, kLightLayout.memberCount, kLightLayout.size));
static_assert(kLightLayout.size == 128, "the frame block's offsets below assume 128-byte lights");
struct LightSource {
    std::byte bytes[kLightLayout.size];
};

// A material as the material block holds it (kMaterialFields laid out).
inline constexpr StructLayout<std::size(kMaterialFields)> kMaterialLayout =
    std140Layout(kMaterialFields);
static_assert(tiles(kMaterialLayout.members, kMaterialLayout.memberCount, kMaterialLayout.size));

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
    // Declared in blocks.glsl too: drivers disagree on whether a block's size counts the
    // padding after its last member.
    std::int32_t padding0, padding1, padding2;
};
static_assert(offsetof(FrameBlock, view) == 0 && offsetof(FrameBlock, projection) == 64);
static_assert(offsetof(FrameBlock, normalToWorld) == 128 && offsetof(FrameBlock, viewPos) == 176);
static_assert(offsetof(FrameBlock, lightCount) == 188 && offsetof(FrameBlock, lights) == 192);
static_assert(offsetof(FrameBlock, ledgerPage) == 1216 && sizeof(FrameBlock) == 1232);

inline constexpr BlockMember kFrameBlockMembers[] = {
    {"view", offsetof(FrameBlock, view), 64, MemberType::Mat4},
    {"projection", offsetof(FrameBlock, projection), 64, MemberType::Mat4},
    {"normalToWorld", offsetof(FrameBlock, normalToWorld), 48, MemberType::Mat3},
    {"viewPos", offsetof(FrameBlock, viewPos), 12, MemberType::Vec3},
    {"lightCount", offsetof(FrameBlock, lightCount), 4, MemberType::Int},
    {"lights", offsetof(FrameBlock, lights), sizeof(LightSource), MemberType::Struct, kMaxLights,
     kLightLayout.members, kLightLayout.memberCount},
    {"ledgerPage", offsetof(FrameBlock, ledgerPage), 4, MemberType::Int},
    {"padding0", offsetof(FrameBlock, padding0), 4, MemberType::Int},
    {"padding1", offsetof(FrameBlock, padding1), 4, MemberType::Int},
    {"padding2", offsetof(FrameBlock, padding2), 4, MemberType::Int},
};

static_assert(tiles(kFrameBlockMembers, std::size(kFrameBlockMembers), sizeof(FrameBlock)));

// MAX_MATERIALS in the shaders (render/shader_constants): every material of a scene fits.
inline constexpr std::size_t kMaxMaterials = phonglab::kMaxMaterials;

struct MaterialBlock {
    std::byte bytes[kMaxMaterials * kMaterialLayout.size];
};
inline constexpr BlockMember kMaterialBlockMembers[] = {
    {"materials", 0, kMaterialLayout.size, MemberType::Struct, kMaxMaterials,
     kMaterialLayout.members, kMaterialLayout.memberCount},
};
static_assert(tiles(kMaterialBlockMembers, std::size(kMaterialBlockMembers),
                    sizeof(MaterialBlock)));
// GL_MAX_UNIFORM_BLOCK_SIZE is at least 16 KiB in OpenGL 3.3 and WebGL2: a block past it fails
// to link on some driver. 256 materials of 64 bytes fill it exactly.
static_assert(sizeof(MaterialBlock) <= 16384, "the material block past GL's minimum block size");

// The blocks a program may read, by GLSL's block name.
struct BlockLayout {
    const char* name;
    std::size_t size;
    const BlockMember* members;
    std::size_t memberCount;
    bool objectsOnly;  // read by the lit objects' programs alone, not the cubes' and lines'
};
inline constexpr BlockLayout kBlocks[] = {
    {"FrameBlock", sizeof(FrameBlock), kFrameBlockMembers, std::size(kFrameBlockMembers), false},
    {"MaterialBlock", sizeof(MaterialBlock), kMaterialBlockMembers,
     std::size(kMaterialBlockMembers), true},
};

// Binding points, one per block.
inline constexpr unsigned kFrameBinding = 0;
inline constexpr unsigned kMaterialBinding = 1;

FrameBlock frameBlock(const LightingFrame& f);
// Writes the materials, resolved (scene/material_spec.h), into the block's first
// materials.size() elements (at most kMaxMaterials) and returns how many bytes that is: the
// part to upload.
std::size_t packMaterials(std::span<const MaterialSpec> materials, MaterialBlock& out);

}  // namespace phonglab::std140
