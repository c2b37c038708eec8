// A MaterialSpec's terms resolved into the colours and strengths the equations use.
#include "scene/material_spec.h"

#include <algorithm>

#include "util/field_count.h"

namespace phonglab {

// Every member is compared (the strengths behind a colour as the header says): a member added
// to MaterialSpec and not here would drop out of Scene's defaulted ==, and a scene file's
// round trip could lose it unseen.
// material_fields.h's rows are compared by the macro below; the others are written out.
#define PHONGLAB_COUNT_MATERIAL_FIELD(...) +1
static_assert(fieldCount<MaterialSpec>() ==
                  8 PHONGLAB_MATERIAL_FIELDS(PHONGLAB_COUNT_MATERIAL_FIELD),
              "compare the new member of MaterialSpec here");
#undef PHONGLAB_COUNT_MATERIAL_FIELD

bool operator==(const MaterialSpec& a, const MaterialSpec& b) {
    auto same = [](float sa, const std::optional<glm::vec3>& ca, float sb,
                   const std::optional<glm::vec3>& cb) { return ca || cb ? ca == cb : sa == sb; };
#define PHONGLAB_SAME_MATERIAL_FIELD(name, ...) a.name == b.name&&
    return PHONGLAB_MATERIAL_FIELDS(PHONGLAB_SAME_MATERIAL_FIELD) a.color == b.color &&
           same(a.ambient, a.ambientColor, b.ambient, b.ambientColor) &&
           same(a.diffuse, a.diffuseColor, b.diffuse, b.diffuseColor) &&
           same(a.specular, a.specularColor, b.specular, b.specularColor) && a.maps == b.maps;
#undef PHONGLAB_SAME_MATERIAL_FIELD
}

std::uint8_t mapBits(const MaterialSpec& m) {
    std::uint8_t bits = 0;
    for (std::size_t i = 0; i < m.maps.size(); ++i) {
        if (!m.maps[i].empty()) bits |= mapBit(static_cast<MapSlot>(i));
    }
    return bits;
}

bool hasTermColours(const MaterialSpec& m) {
    return m.ambientColor || m.diffuseColor || m.specularColor;
}

bool needsTermColours(std::span<const MaterialSpec> materials) {
    return std::any_of(materials.begin(), materials.end(),
                       [](const MaterialSpec& m) { return hasTermColours(m) || mapBits(m) != 0; });
}

Material resolveMaterial(const MaterialSpec& s, const glm::vec3& tint) {
    Material m;
    m.color = s.color * tint;
#define PHONGLAB_COPY_MATERIAL_FIELD(name, ...) m.name = s.name;
    PHONGLAB_MATERIAL_FIELDS(PHONGLAB_COPY_MATERIAL_FIELD)
#undef PHONGLAB_COPY_MATERIAL_FIELD
    // Each colour is multiplied by the tint as the object colour is, so that a term without a
    // colour of its own has exactly the object colour.
    auto term = [&](float strength, const std::optional<glm::vec3>& colour, float& outStrength,
                    glm::vec3& outColour) {
        outStrength = colour ? 1.0f : strength;
        outColour = colour.value_or(s.color) * tint;
    };
    term(s.ambient, s.ambientColor, m.ambient, m.ambientColor);
    term(s.diffuse, s.diffuseColor, m.diffuse, m.diffuseColor);
    term(s.specular, s.specularColor, m.specular, m.specularColor);
    return m;
}

}  // namespace phonglab
