// The lab's Dear ImGui panel and help overlay: they edit LabState and raise LabRequests. Its
// sections are made from the scene schema, one widget per parameter.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "app/widget_layout.h"
#include "geometry/mesh.h"
#include "lab/lab_state.h"
#include "scene/normal_matrix_error.h"

struct ImDrawList;  // imgui.h

namespace phonglab {

// The panel is a column on the left of the window; the 3D view is the rest.
inline constexpr float kPanelWidth = 360.0f;

struct PanelContext {
    bool msaaAvailable = false;      // the window was made with 4 samples
    WidgetLayout* layout = nullptr;  // records each widget's rectangle when set
    // The "use normal matrix" switch's figures for object 0's mesh (scene/normal_matrix_error).
    std::optional<NormalMatrixError> normalMatrixError;
    std::string refused;  // why render would refuse the scene as drawn (refusedAsDrawn)
};

// Draws the panel window. Call between ImGui::NewFrame and ImGui::Render. Returns the window's
// draw list (the panel cache shows it from a texture while it does not change).
ImDrawList* drawPanel(LabState& state, const LabStats& stats, LabRequests& requests,
                      const PanelContext& context);

// Draws the key list when state.view.showHelp is set.
// Two tabs, the keys and the chapter's exercises, each of which fits a 600-pixel window.
void drawHelpOverlay(LabState& state, const PanelContext& context);

}  // namespace phonglab
