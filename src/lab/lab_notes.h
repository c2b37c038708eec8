// What the lab says beside the view after a switch, the same on both faces.
#pragma once

#include <cstddef>
#include <exception>
#include <string>

#include "lab/lab_state.h"

namespace phonglab {

// What a note is of: G, N or a classic mistake (X).
enum class NoteSwitch { Guard, NormalMatrix, Mistake };

// The note for that switch having changed `changed` pixels of the view (0: where it shows
// instead, the demo scene for G, N and no-normal-matrix), in state.lastNote and state.noteDemo.
void noteSwitch(LabState& state, NoteSwitch which, std::size_t changed);

// G, N and several mistakes change nothing in many views (the default cube keeps its normals
// under mat3(model); no highlight falls where N.L <= 0): after a change of one, the lab says so,
// and where they show, rather than leave the learner to wonder whether the key worked; switched
// back, the note goes. `changed(was, now)` counts the pixels two scenes differ in (the face's
// renderer); its error goes to lastError. Whether the note changed.
template <typename CountChanged>
bool noteSwitchChange(LabState& state, const Shading& before, CountChanged changed) {
    const Shading& now = state.scene.shading;
    const bool guard = now.specularGuard != before.specularGuard;
    const bool normals = now.normalMatrix != before.normalMatrix;
    const bool mistake = now.mistake != before.mistake;
    if (!guard && !normals && !mistake) return false;
    const bool hadNote = !state.lastNote.empty();
    // Back to what the note's switch was made from: nothing to say any more.
    const std::optional<Shading> from = state.noteBefore;
    state.lastNote.clear();
    state.noteDemo.reset();
    state.noteBefore.reset();
    if (from && from->specularGuard == now.specularGuard &&
        from->normalMatrix == now.normalMatrix && from->mistake == now.mistake) {
        return hadNote;
    }
    if (mistake && now.mistake == Mistake::None) return hadNote;
    Scene was = state.scene;
    was.shading = before;
    try {
        noteSwitch(state,
                   guard     ? NoteSwitch::Guard
                   : normals ? NoteSwitch::NormalMatrix
                             : NoteSwitch::Mistake,
                   changed(was, state.scene));
        state.noteBefore = from ? from : std::optional<Shading>(before);
        return true;
    } catch (const std::exception& e) {
        state.lastError = e.what();
        return false;
    }
}

}  // namespace phonglab
