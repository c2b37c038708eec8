// The lab's keys: one table for the help overlay and the handler, so they cannot disagree.
#pragma once

#include <span>
#include <string_view>

#include "app/lab_state.h"

namespace phonglab {

struct KeyBinding {
    std::string_view keys;  // as shown to the user
    std::string_view action;
};

// Every key the lab understands, held keys and mouse included, in the order the help lists them.
std::span<const KeyBinding> keyBindings();

// Applies a one-shot key press (a GLFW key code) to the state; false if the key means nothing.
// Held keys (W/A/S/D, Space, Ctrl, Shift) are read by the camera each frame instead.
// `mods` are GLFW's modifier bits: Ctrl+S saves the scene.
bool applyKeyPress(int glfwKey, LabState& state, LabRequests& requests, int mods = 0);

// Restores the chapter's defaults for everything a learner can change, keeping the window size.
void resetToChapterDefaults(LabState& state);

}  // namespace phonglab
