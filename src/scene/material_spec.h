// MaterialSpec: a material as the scene gives it, each term a strength or a colour of its own,
// and the Material the equations see, resolved from it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "lighting/light_terms.h"
#include "lighting/map_texels.h"

namespace phonglab {

// The Basic Lighting chapter gives each term a strength, multiplied by the object colour
// (ambientStrength * objectColor); the Materials chapter gives each its own colour
// (material.ambient). A term's colour, when set, replaces its strength and the object colour;
// the strength is kept, so that dropping the colour gives the strength back.
struct MaterialSpec {
    glm::vec3 color{1.0f, 0.5f, 0.31f};
    float ambient = 0.5f;
    float diffuse = 1.0f;
    float specular = 0.5f;
    PHONGLAB_MATERIAL_FIELDS(PHONGLAB_FIELD_MEMBER)  // shininess, ...: lighting/material_fields.h
    std::optional<glm::vec3> ambientColor, diffuseColor, specularColor;
    // By MapSlot: each map's source (image/map_source.h: builtin:NAME or a file), empty for
    // none. A map's texel takes the place of its terms' colour; their strengths stay.
    std::array<std::string, 3> maps;
    const std::string& map(MapSlot s) const { return maps[static_cast<std::size_t>(s)]; }
    std::string& map(MapSlot s) { return maps[static_cast<std::size_t>(s)]; }
    // Equal when they draw the same: a strength kept behind a colour is not compared (a scene
    // file writes the colour alone, and reads back equal).
    friend bool operator==(const MaterialSpec& a, const MaterialSpec& b);
};

// The maps the material has, as mapBit()s.
std::uint8_t mapBits(const MaterialSpec& m);

// Whether any term has a colour of its own.
bool hasTermColours(const MaterialSpec& m);
// Whether any material of the list has term colours or maps: the frame then sums each term times
// its own colour (MATERIAL_TERM_COLOURS), else, exactly as the chapter, the lights' sum times the
// object colour.
bool needsTermColours(std::span<const MaterialSpec> materials);

// The equations' material: a term with a colour has strength 1 and that colour, one without its
// strength and the object colour; every colour multiplied by `tint` (a grid copy's).
Material resolveMaterial(const MaterialSpec& m, const glm::vec3& tint = glm::vec3(1.0f));

}  // namespace phonglab
