// The notes after a switch, for both faces.
#include "lab/lab_notes.h"

#include "scene/demo_scene.h"

namespace phonglab {

void noteSwitch(LabState& state, NoteSwitch which, std::size_t changed) {
    const Mistake mistake = state.scene.shading.mistake;
    const std::string key =
        which == NoteSwitch::Guard ? "G (the specular guard)"
        : which == NoteSwitch::NormalMatrix
            ? "N (the normal matrix)"
            : "X (the mistake " + std::string(kMistakeNames[static_cast<std::size_t>(mistake)]) +
                  ")";
    if (changed > 0) {
        state.lastNote = key + " changes " + std::to_string(changed) + " pixels of this view";
        return;
    }
    // Where it shows: the demo scene of the guard or the normal matrix (no-normal-matrix is the
    // normal matrix left out); a mistake without a demo, in words.
    const char* demoName = which == NoteSwitch::Guard ? "guard"
                           : which == NoteSwitch::NormalMatrix || mistake == Mistake::NoNormalMatrix
                               ? "normal-matrix"
                               : nullptr;
    if (demoName == nullptr) {
        state.lastNote = key + " changes nothing here, no pixel of this view: move the camera or " +
                         "the light, or try another mesh (M), where it shows";
        return;
    }
    const std::size_t demo = demoSceneFor(demoName);
    state.lastNote = key + " changes nothing here, no pixel of this view: " +
                     std::string(kDemoScenes[demo].hidden) + "; the demo " +
                     std::string(kDemoScenes[demo].name) + " shows it (--scene " +
                     std::string(kDemoPrefix) + std::string(kDemoScenes[demo].name) + ")";
    state.noteDemo = demo;
}

}  // namespace phonglab
