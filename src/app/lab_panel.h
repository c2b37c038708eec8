// The lab's Dear ImGui panel and help overlay: they edit LabState and raise LabRequests. Its
// sections are made from the scene schema, one widget per parameter.
#pragma once

#include <memory>
#include <string>

#include "app/lab_state.h"
#include "app/widget_layout.h"
#include "geometry/mesh.h"

namespace phonglab {

// The panel is a column on the left of the window; the 3D view is the rest.
inline constexpr float kPanelWidth = 360.0f;

struct PanelContext {
    bool msaaAvailable = false;               // the window was made with 4 samples
    WidgetLayout* layout = nullptr;           // records each widget's rectangle when set
    std::shared_ptr<const Mesh> object0Mesh;  // what object 0 is drawn with (normal matrix)
    std::string meshError;                    // why the last mesh asked for could not be made
};

// Draws the panel window. Call between ImGui::NewFrame and ImGui::Render.
void drawPanel(LabState& state, const LabStats& stats, LabRequests& requests,
               const PanelContext& context);

// Draws the key list when state.view.showHelp is set.
void drawHelpOverlay(LabState& state);

// The figures the panel shows for the "use normal matrix" switch: the largest angle between
// normals transformed by mat3(model) and by the normal matrix, over object 0's mesh's normals,
// and over all 26 face, edge and corner directions (what a rounder mesh would show).
struct NormalMatrixError {
    float drawnMeshDegrees;
    float allDirectionsDegrees;
};
NormalMatrixError normalMatrixError(const Scene& scene,
                                    const std::shared_ptr<const Mesh>& object0Mesh);

}  // namespace phonglab
