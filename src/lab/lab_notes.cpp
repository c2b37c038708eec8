// The notes after a switch, for both faces.
#include "lab/lab_notes.h"

#include "scene/demo_scene.h"

namespace phonglab {

void noteSwitch(LabState& state, bool guard, std::size_t changed) {
    const char* key = guard ? "G (the specular guard)" : "N (the normal matrix)";
    if (changed == 0) {
        const std::size_t demo = demoSceneFor(guard ? "guard" : "normal-matrix");
        state.lastNote = std::string(key) + " changes nothing here, no pixel of this view: " +
                         std::string(kDemoScenes[demo].hidden) + "; the demo " +
                         std::string(kDemoScenes[demo].name) + " shows it (--scene " +
                         std::string(kDemoPrefix) + std::string(kDemoScenes[demo].name) + ")";
        state.noteDemo = demo;
    } else {
        state.lastNote =
            std::string(key) + " changes " + std::to_string(changed) + " pixels of this view";
    }
}

}  // namespace phonglab
