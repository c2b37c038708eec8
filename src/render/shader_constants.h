// The defines every shader stage gets from C++, so that no number is written on both sides: the
// attribute locations (render/vertex_layout.h) and the named constants of the C++ tables: each
// light kind (LIGHT_POINT ...), mistake (MISTAKE_NO_CLAMP ...) and term view (VIEW_N_DOT_L ...),
// its value its place in the table; the material struct's members (MATERIAL_FIELDS, from
// kMaterialFields) and the material block's length (MAX_MATERIALS). A new row of a table is a
// new constant or member with nothing edited in the shaders' declarations.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace phonglab {

std::vector<std::string> commonShaderDefines();

// "n-dot-l" with prefix "VIEW_": "VIEW_N_DOT_L".
std::string constantName(const std::string& prefix, std::string_view name);

}  // namespace phonglab
