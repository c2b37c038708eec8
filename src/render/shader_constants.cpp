// The shaders' constants made from the C++ tables.
#include "render/shader_constants.h"

#include <cctype>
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
    add("MISTAKE_", kMistakeNames);
    add("VIEW_", kTermViewNames);
    for (std::size_t i = 0; i < kMapSlotNames.size(); ++i) {
        d.push_back(constantName("MAP_", kMapSlotNames[i]) + " " +
                    std::to_string(mapBit(static_cast<MapSlot>(i))));
    }
    // The material struct's members, from its table (light_types.glsl declares
    // `struct Material { MATERIAL_FIELDS };`), and the material block's length.
    std::string fields = "MATERIAL_FIELDS";
    for (const MaterialField& f : kMaterialFields) {
        fields += std::string(" ") + glslType(f.type) + " " + f.name + ";";
    }
    d.push_back(fields);
    // A light's members, from theirs (`struct LightSource { LIGHT_FIELDS };`).
    std::string light = "LIGHT_FIELDS";
    for (const LightField& f : kLightFields) {
        light += std::string(" ") + glslType(f.type) + " " + f.name + ";";
    }
    d.push_back(light);
    d.push_back("MAX_MATERIALS " + std::to_string(kMaxMaterials));
    return d;
}

}  // namespace phonglab
