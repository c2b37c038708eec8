// The panel's widgets, each recorded in the layout dump by its name: a section's header, a
// button, a parameter's widget made from its schema row.
#pragma once

#include <string>

#include <imgui.h>

#include "app/lab_panel.h"
#include "lab/panel_sections.h"
#include "scene/scene_schema.h"

namespace phonglab {

// Dear ImGui 1.86 clamps a value typed with Ctrl+click only with this flag.
inline constexpr ImGuiSliderFlags kClamp = ImGuiSliderFlags_AlwaysClamp;

// The last item's rectangle, as NAME in the layout dump (when one is being written).
void record(const PanelContext& c, const std::string& name);
// ImGui::SameLine() when a radio button labelled `label` fits after the last item, else the
// next line: a row of radio buttons wraps rather than cut its last label.
void sameLineIfFits(const std::string& label);
// "open/NAME" over the last item (a section's header) while the section is open: a rectangle
// only, so that what is hovered keeps the header's own name.
void recordOpen(const PanelContext& c, const std::string& name);
// A collapsing section header, recorded as "section/NAME" so that tests can open and close it,
// and as "open/NAME" too while it is open. Its title, name and whether it starts open are the
// lab model's (lab/panel_sections.h); `open` opens it at the start too.
bool section(const PanelContext& c, PanelSection which, bool open = false);
// A button, recorded as "button/LABEL".
bool button(const PanelContext& c, const char* label);
// One parameter's widget. Whatever is typed or dragged, the value kept is one that `render`
// accepts: it goes through the same check as the command line, else the edit is undone.
template <typename Owner>
void paramWidget(const Param<Owner>& p, Owner& owner, const std::string& path,
                 const PanelContext& c);
extern template void paramWidget(const Param<Scene>&, Scene&, const std::string&,
                                 const PanelContext&);
extern template void paramWidget(const Param<Light>&, Light&, const std::string&,
                                 const PanelContext&);
extern template void paramWidget(const Param<MaterialSpec>&, MaterialSpec&, const std::string&,
                                 const PanelContext&);
extern template void paramWidget(const Param<Object>&, Object&, const std::string&,
                                 const PanelContext&);
// The scene's parameters of `section` (lab/panel_sections.h). The window leaves out the size
// (the window's own), the viewer (the side view sets it) and exercise 1's time (the light's
// clock below): those without a widget, except the grid's two.
void sceneParamsOf(LabState& s, PanelSection section, const PanelContext& c);

// The sections with files of their own (app/inspect_panel.cpp, app/exercise_panel.cpp).
void inspectSection(LabState& s, const LabStats& st, LabRequests& req, const PanelContext& c);
void exerciseSection(LabState& s, const LabStats& st, LabRequests& r, const PanelContext& c);

}  // namespace phonglab
