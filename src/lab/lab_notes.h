// What the lab says beside the view after a switch, the same on both faces.
#pragma once

#include <cstddef>
#include <exception>
#include <string>

#include "lab/lab_state.h"

namespace phonglab {

// The note for G or N having changed `changed` pixels of the view (0: where the demo scene
// shows it instead), in state.lastNote and state.noteDemo.
void noteSwitch(LabState& state, bool guard, std::size_t changed);

// G and N change nothing in many views (the default cube keeps its normals under mat3(model);
// no highlight falls where N.L <= 0): after a change of either, the lab says so, and where they
// show, rather than leave the learner to wonder whether the key worked. `changed(was, now)`
// counts the pixels two scenes differ in (the face's renderer); its error goes to lastError.
// Whether a note was written.
template <typename CountChanged>
bool noteSwitchChange(LabState& state, const Shading& before, CountChanged changed) {
    const Shading& now = state.scene.shading;
    const bool guard = now.specularGuard != before.specularGuard;
    const bool normals = now.normalMatrix != before.normalMatrix;
    if (!guard && !normals) return false;
    state.lastNote.clear();
    state.noteDemo.reset();
    Scene was = state.scene;
    was.shading = before;
    try {
        noteSwitch(state, guard, changed(was, state.scene));
        return true;
    } catch (const std::exception& e) {
        state.lastError = e.what();
        return false;
    }
}

}  // namespace phonglab
