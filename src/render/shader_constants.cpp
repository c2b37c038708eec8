// The shaders' constants made from the C++ tables.
#include "render/shader_constants.h"

#include <cctype>
#include <span>
#include <string_view>

#include "lighting/light_terms.h"
#include "lighting/map_texels.h"
#include "lighting/mistake.h"
#include "lighting/term_view.h"
#include "render/vertex_layout.h"
#include "scene/scene_schema.h"

namespace phonglab {

std::string constantName(const std::string& prefix, std::string_view name) {
    std::string out = prefix;
    for (const char c : name) {
        out += c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    return out;
}

std::vector<std::string> commonShaderDefines() {
    std::vector<std::string> d = location::defines();
    auto add = [&](const std::string& prefix, const auto& names) {
        for (std::size_t i = 0; i < names.size(); ++i) {
            d.push_back(constantName(prefix, names[i]) + " " + std::to_string(i));
        }
    };
    add("LIGHT_", kLightKindNames);
    add("AMBIENT_FALLOFF_", kAmbientFalloffNames);
    add("MISTAKE_", kMistakeNames);
    add("VIEW_", kTermViewNames);
    for (std::size_t i = 0; i < kMapSlotNames.size(); ++i) {
        d.push_back(constantName("MAP_", kMapSlotNames[i]) + " " +
                    std::to_string(mapBit(static_cast<MapSlot>(i))));
    }
    // The material's and a light's struct members, from their tables (light_types.glsl declares
    // `struct Material { MATERIAL_FIELDS };` and `struct LightSource { LIGHT_FIELDS };`).
    auto members = [](std::string name, std::span<const ShaderField> fields) {
        for (const ShaderField& f : fields)
            name += std::string(" ") + glslType(f.type) + " " + f.name + ";";
        return name;
    };
    d.push_back(members("MATERIAL_FIELDS", kMaterialFields));
    d.push_back(members("LIGHT_FIELDS", kLightFields));
    // The material block's length.
    d.push_back("MAX_MATERIALS " + std::to_string(kMaxMaterials));
    return d;
}

}  // namespace phonglab
