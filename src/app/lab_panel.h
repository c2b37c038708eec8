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

// The figures the panel shows for the "use normal matrix" switch: the largest angle between
// normals transformed by mat3(model) and by the normal matrix, over the drawn mesh's normals,
// and over all 26 face, edge and corner directions (what a rounder mesh would show).
struct NormalMatrixError {
    float drawnMeshDegrees;
    float allDirectionsDegrees;
};
NormalMatrixError normalMatrixError(const Scene& scene);

}  // namespace phonglab
