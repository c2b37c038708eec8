// The Lighting maps chapter's material: the maps' texels at a fragment take the place of its
// colours. The same in shaders/maps.glsl.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include <glm/vec3.hpp>

#include "lighting/light_terms.h"

namespace phonglab {

// The Lighting maps chapter's maps: a diffuse map (the ambient and diffuse terms' colour), a
// specular map (the specular term's) and an emission map (added to the lit colour).
enum class MapSlot : std::uint8_t { Diffuse = 0, Specular, Emission };
inline constexpr std::array<std::string_view, 3> kMapSlotNames = {"diffuse", "specular",
                                                                  "emission"};
// A set of maps as bits (1 << MapSlot): what a pipeline samples.
inline constexpr std::uint8_t mapBit(MapSlot s) {
    return static_cast<std::uint8_t>(1u << static_cast<unsigned>(s));
}

// What the maps give at one fragment (each channel in [0, 1]).
struct MapTexels {
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
    glm::vec3 emission{0.0f};
};

// `m` with the texels of the maps in `maps` (mapBit()s) in place of its colours, times `tint`
// (a grid copy's, as the colours it replaces are): a diffuse map's is the ambient and diffuse
// colour, a specular map's the specular colour. The strengths stay; the emission is not a
// colour of the material's but added to the lit colour (ViewSums::emission).
Material withMapTexels(Material m, std::uint8_t maps, const MapTexels& t, const glm::vec3& tint);

}  // namespace phonglab
