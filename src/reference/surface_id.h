// SurfaceId: which surface a pixel shows, in 32 bits: what it is, which object or light, which
// face.
#pragma once

#include <cstdint>

namespace phonglab {

enum class SurfaceKind : std::uint32_t { Background = 0, Object = 1, LightCube = 2 };

// Bits 31-30: the kind; 29-12: the object's (or light's) index, up to 262143; 11-0: the face.
// A face number is only ever compared with its neighbours' (to find interior pixels), so faces
// past 4095 wrap: two triangles 4096 apart are never adjacent.
class SurfaceId {
  public:
    static constexpr std::uint32_t kMaxIndex = (1u << 18) - 1;

    constexpr SurfaceId() = default;
    static constexpr SurfaceId object(std::uint32_t index, std::uint32_t face) {
        return SurfaceId(SurfaceKind::Object, index, face);
    }
    static constexpr SurfaceId lightCube(std::uint32_t light, std::uint32_t face) {
        return SurfaceId(SurfaceKind::LightCube, light, face);
    }

    constexpr SurfaceKind kind() const { return static_cast<SurfaceKind>(bits_ >> 30); }
    constexpr std::uint32_t index() const { return (bits_ >> 12) & kMaxIndex; }
    constexpr std::uint32_t face() const { return bits_ & 0xfffu; }
    constexpr std::uint32_t bits() const { return bits_; }
    friend constexpr bool operator==(SurfaceId, SurfaceId) = default;

  private:
    constexpr SurfaceId(SurfaceKind k, std::uint32_t index, std::uint32_t face)
        : bits_(static_cast<std::uint32_t>(k) << 30 | (index & kMaxIndex) << 12 | (face & 0xfffu)) {
    }
    std::uint32_t bits_ = 0;
};
static_assert(sizeof(SurfaceId) == 4);

}  // namespace phonglab
