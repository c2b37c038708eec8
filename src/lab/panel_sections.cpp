// Where the scene's own parameters sit in the panel.
#include "lab/panel_sections.h"

namespace phonglab {

namespace {

// The scene parameters that are not where their schema group puts them.
struct ParamPlace {
    std::string_view key;
    PanelSection section;
};
constexpr ParamPlace kParamPlaces[] = {
    {"grid", PanelSection::Objects},
    {"spacing", PanelSection::Objects},
    {"size", PanelSection::View},
    {"viewer", PanelSection::View},
};

}  // namespace

PanelSection sceneParamSection(std::string_view group, std::string_view key) {
    for (const ParamPlace& p : kParamPlaces) {
        if (p.key == key) return p.section;
    }
    if (group == "shading") return PanelSection::Shading;
    if (group == "camera") return PanelSection::View;
    return PanelSection::Lights;
}

}  // namespace phonglab
