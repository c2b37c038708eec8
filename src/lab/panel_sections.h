// The lab panel's sections in their order, and where each scene parameter is: one table for
// the window (ImGui's collapsing headers) and the page (its headings).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace phonglab {

enum class PanelSection : std::uint8_t {
    Inspect,
    Exercise,
    Split,
    Materials,
    Shading,
    Lights,
    Objects,
    View,
    Stats
};

struct PanelSectionRow {
    PanelSection section;
    std::string_view name;   // the layout dump's "section/NAME", the page's data-section
    std::string_view title;  // as both faces head it
    bool open;               // open when the lab starts
};

// In the panel's order: the inspected point first (its figures follow what the sections below
// change), the learner's program, the split, then the scene's parts.
inline constexpr std::array<PanelSectionRow, 9> kPanelSections = {{
    {PanelSection::Inspect, "inspect", "Inspect (I, then a click on the view)", true},
    {PanelSection::Exercise, "exercise", "Exercise: your own shaders", false},
    {PanelSection::Split, "split", "Split view (B)", false},
    {PanelSection::Materials, "materials", "Materials (exercise 2)", true},
    {PanelSection::Shading, "shading", "Shading (exercises 3, 4)", true},
    {PanelSection::Lights, "lights", "Lights (exercise 1)", true},
    {PanelSection::Objects, "objects", "Objects", false},
    {PanelSection::View, "view", "Camera and view", false},
    {PanelSection::Stats, "stats", "Stats", false},
}};

constexpr const PanelSectionRow& panelSection(PanelSection s) {
    for (const PanelSectionRow& r : kPanelSections) {
        if (r.section == s) return r;
    }
    return kPanelSections[0];
}

// The section a scene parameter is in, from its schema group ("", "camera", "shading") and
// key: the shading's in Shading, the camera's and the image's size and viewer in Camera and
// view, the grid's in Objects, the rest of the scene's (the light cubes, the background, exercise
// 1's time) in Lights. A light's parameters are in Lights, a material's in Materials and an
// object's in Objects.
PanelSection sceneParamSection(std::string_view group, std::string_view key);

}  // namespace phonglab
