// The Materials chapter's table: the 24 materials of SGI's teapots demo (OpenGL/VRML), each
// term a colour of its own, and the shininess as a fraction of 128.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include <glm/vec3.hpp>

#include "scene/material_spec.h"

namespace phonglab {

struct TableMaterial {
    std::string_view name;
    glm::vec3 ambient, diffuse, specular;
    float shininess;  // the table's: the exponent is this times 128, as the chapter says
};

inline constexpr std::size_t kTableMaterialCount = 24;
extern const std::array<TableMaterial, kTableMaterialCount> kMaterialTable;
// The names alone, in the table's order (the choices of --material and of a sweep's axis).
extern const std::array<std::string_view, kTableMaterialCount> kMaterialTableNames;

// The table's entry `name` (as kMaterialTableNames spells it), if there is one.
const TableMaterial* findTableMaterial(std::string_view name);
// `m` with the entry's three colours and shininess * 128; its object colour and strengths kept
// (the colours replace them while set).
MaterialSpec withTableMaterial(MaterialSpec m, const TableMaterial& entry);
// The entry `m` is exactly (its three colours and its shininess), if any: what the panel's
// chooser shows.
std::optional<std::size_t> tableMaterialOf(const MaterialSpec& m);

}  // namespace phonglab
