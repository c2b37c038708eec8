// Shading shorthands to axes and back.
#include "lighting/shading.h"

namespace phonglab {

void applyShorthand(Shading& s, const ShadingShorthand& shorthand) {
    s.evaluate = shorthand.evaluate;
    s.specular = shorthand.specular;
    s.normals = shorthand.normals;
    s.model = shorthand.model;
}

std::optional<std::string_view> shorthandOf(const Shading& s) {
    for (const ShadingShorthand& h : kShadingShorthands) {
        if (h.evaluate == s.evaluate && h.specular == s.specular && h.normals == s.normals &&
            h.model == s.model) {
            return h.name;
        }
    }
    return std::nullopt;
}

}  // namespace phonglab

namespace phonglab {
std::string describe(const Shading& s) {
    const auto shorthand = shorthandOf(s);
    std::string name =
        shorthand ? std::string(*shorthand)
                  : std::string(kEvaluateNames[static_cast<std::size_t>(s.evaluate)]) + "+" +
                        std::string(kSpecularModelNames[static_cast<std::size_t>(s.specular)]) +
                        "+" + std::string(kNormalSourceNames[static_cast<std::size_t>(s.normals)]) +
                        (s.model == LightingModel::Custom ? "+custom" : "");
    name += ", " + std::string(kLightingSpaceNames[static_cast<std::size_t>(s.space)]) + " space";
    if (s.view != TermView::Lit) {
        name += ", view " + std::string(kTermViewNames[static_cast<std::size_t>(s.view)]);
    }
    if (s.mistake != Mistake::None) {
        name += ", mistake " + std::string(kMistakeNames[static_cast<std::size_t>(s.mistake)]);
    }
    return name;
}
}  // namespace phonglab
