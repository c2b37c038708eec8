// The lab's Dear ImGui panel and help overlay: they edit LabState and raise LabRequests.
#pragma once

#include "app/lab_state.h"

namespace phonglab {

struct PanelContext {
    bool msaaAvailable = false;  // the window was made with 4 samples
};

// Draws the panel window. Call between ImGui::NewFrame and ImGui::Render.
void drawPanel(LabState& state, const LabStats& stats, LabRequests& requests,
               const PanelContext& context);

// Draws the key list when state.view.showHelp is set.
void drawHelpOverlay(LabState& state);

// The two figures the panel shows for the "use normal matrix" switch: the largest angle error
// of mat3(model) against the normal matrix over the cube's face normals, and over all 26
// face, edge and corner directions (what a rounder mesh would show).
struct NormalMatrixError {
    float cubeFacesDegrees;
    float allDirectionsDegrees;
};
NormalMatrixError normalMatrixError(const Scene& scene);

}  // namespace phonglab
