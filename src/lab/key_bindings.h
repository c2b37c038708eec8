// The lab's keys: one table for the help overlay and the handler, so they cannot disagree.
#pragma once

#include <span>
#include <string_view>

#include "lab/lab_state.h"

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

// Restores the chapter's defaults for everything a learner can change, keeping the window size;
// the status lines (saved, copied) go too, since they describe what was before.
void resetToChapterDefaults(LabState& state);
// Demo scene `demo` (scene/demo_scene.h) in place of the scene, as a reset leaves the rest; the
// note says what it shows and which key to press.
void openDemoScene(LabState& state, std::size_t demo);
// The chapter's camera, everything else kept; the copied command goes with the old view.
void resetCamera(LabState& state);
// An orbit camera that sees all of exercise 1's path of light 0.
void framePath(LabState& state);

// For each of the chapter's four exercises, the keys and views that show it (the F1 help).
struct ExerciseGuide {
    std::string_view exercise;
    std::string_view how;
};
std::span<const ExerciseGuide> exerciseGuides();

}  // namespace phonglab
