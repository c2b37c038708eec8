// Key table and one-shot key handling.
#include "app/key_bindings.h"

#include <array>

// GLFW must not include GL headers of its own: libepoxy provides GL.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace phonglab {

std::span<const KeyBinding> keyBindings() {
    static constexpr std::array<KeyBinding, 21> table = {{
        {"W / S", "move forward / back (fly)"},
        {"A / D", "move left / right (fly)"},
        {"Space / Left Ctrl", "move up / down (fly)"},
        {"Shift (held)", "move 4x faster"},
        {"Right mouse drag", "look around (fly)"},
        {"Left mouse drag", "orbit the target (orbit)"},
        {"Scroll", "zoom, fov 1-90 (fly) / dolly (orbit)"},
        {"C", "switch fly / orbit camera"},
        {"1 2 3 4", "shading: phong, gouraud, blinn, flat"},
        {"V", "lighting space: world / view"},
        {"N", "use the normal matrix on / off"},
        {"G", "specular guard on / off"},
        {"L", "show / hide the light cube"},
        {"P", "light animation: play / pause"},
        {"R", "reset to the chapter's defaults"},
        {"Tab", "show / hide the panel"},
        {"F1", "this help"},
        {"F12", "screenshot of the 3D view"},
        {"M", "mesh: cube / sphere"},
        {"K", "copy the `phonglab render` command"},
        {"Esc", "quit"},
    }};
    return table;
}

void resetToChapterDefaults(LabState& state) {
    const int w = state.scene.width;
    const int h = state.scene.height;
    state.scene = Scene{};
    state.scene.width = w;
    state.scene.height = h;
    state.animation = LightAnimationState{};
    state.wireframe = false;
}

bool applyKeyPress(int key, LabState& s, LabRequests& r) {
    switch (key) {
        case GLFW_KEY_1:
            s.scene.shading = ShadingModel::Phong;
            return true;
        case GLFW_KEY_2:
            s.scene.shading = ShadingModel::Gouraud;
            return true;
        case GLFW_KEY_3:
            s.scene.shading = ShadingModel::Blinn;
            return true;
        case GLFW_KEY_4:
            s.scene.shading = ShadingModel::Flat;
            return true;
        case GLFW_KEY_V:
            s.scene.space =
                s.scene.space == LightingSpace::World ? LightingSpace::View : LightingSpace::World;
            return true;
        case GLFW_KEY_N:
            s.scene.useNormalMatrix = !s.scene.useNormalMatrix;
            return true;
        case GLFW_KEY_G:
            s.scene.phong.specularGuard = !s.scene.phong.specularGuard;
            return true;
        case GLFW_KEY_L:
            s.scene.showLightCube = !s.scene.showLightCube;
            return true;
        case GLFW_KEY_P:
            s.animation.playing = !s.animation.playing;
            if (s.animation.playing) s.animation.onPath = true;
            return true;
        case GLFW_KEY_C:
            s.cameraMode = s.cameraMode == CameraMode::Fly ? CameraMode::Orbit : CameraMode::Fly;
            return true;
        case GLFW_KEY_M:
            s.scene.mesh = s.scene.mesh == MeshKind::Cube ? MeshKind::Sphere : MeshKind::Cube;
            return true;
        case GLFW_KEY_K:
            r.copyCommand = true;
            return true;
        case GLFW_KEY_R:
            r.reset = true;
            return true;
        case GLFW_KEY_TAB:
            s.view.showPanel = !s.view.showPanel;
            return true;
        case GLFW_KEY_F1:
            s.view.showHelp = !s.view.showHelp;
            return true;
        case GLFW_KEY_F12:
            r.screenshot = true;
            return true;
        case GLFW_KEY_ESCAPE:
            r.quit = true;
            return true;
        default:
            return false;
    }
}

}  // namespace phonglab
