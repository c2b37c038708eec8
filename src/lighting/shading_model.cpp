// Name lookups for shading models and lighting spaces.
#include "lighting/shading_model.h"

namespace phonglab {

std::optional<ShadingModel> parseShadingModel(std::string_view text) {
    for (std::size_t i = 0; i < kShadingModelNames.size(); ++i) {
        if (kShadingModelNames[i] == text) return static_cast<ShadingModel>(i);
    }
    return std::nullopt;
}

std::optional<LightingSpace> parseLightingSpace(std::string_view text) {
    for (std::size_t i = 0; i < kLightingSpaceNames.size(); ++i) {
        if (kLightingSpaceNames[i] == text) return static_cast<LightingSpace>(i);
    }
    return std::nullopt;
}

}  // namespace phonglab
