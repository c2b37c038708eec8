// Key table and one-shot key handling.
#include "app/key_bindings.h"

#include <array>

// GLFW must not include GL headers of its own: libepoxy provides GL.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace phonglab {

std::span<const KeyBinding> keyBindings() {
    static constexpr std::array<KeyBinding, 24> table = {{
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
        {"T", "term view: lit, ambient, diffuse, specular, N.L, spec base, normals, clip"},
        {"X", "next classic mistake (none, no-normal-matrix, reversed-light, ...)"},
        {"L", "show / hide the light cubes"},
        {"P", "light animation: play / pause"},
        {"R", "reset to the chapter's defaults"},
        {"Tab", "show / hide the panel"},
        {"F1", "this help"},
        {"F12", "screenshot of the 3D view"},
        {"M", "mesh of every object: cube / sphere"},
        {"K", "copy the `phonglab render` command"},
        {"Ctrl+S", "save the scene to phonglab-DATE-TIME.json"},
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

namespace {
void shorthand(LabState& s, int index) {
    applyShorthand(s.scene.shading, kShadingShorthands[static_cast<std::size_t>(index)]);
}
// The next of an enum's values, after the last the first.
template <typename Enum, std::size_t N>
Enum next(Enum e, const std::array<std::string_view, N>&) {
    return static_cast<Enum>((static_cast<std::size_t>(e) + 1) % N);
}
}  // namespace

bool applyKeyPress(int key, LabState& s, LabRequests& r, int mods) {
    if ((mods & GLFW_MOD_CONTROL) != 0) {
        if (key != GLFW_KEY_S) return false;
        r.saveScene = true;
        return true;
    }
    Shading& sh = s.scene.shading;
    switch (key) {
        case GLFW_KEY_1:
        case GLFW_KEY_2:
        case GLFW_KEY_3:
        case GLFW_KEY_4:
            shorthand(s, key - GLFW_KEY_1);
            return true;
        case GLFW_KEY_V:
            sh.space =
                sh.space == LightingSpace::World ? LightingSpace::View : LightingSpace::World;
            return true;
        case GLFW_KEY_T:
            sh.view = next(sh.view, kTermViewNames);
            return true;
        case GLFW_KEY_X:
            sh.mistake = next(sh.mistake, kMistakeNames);
            return true;
        case GLFW_KEY_N:
            sh.normalMatrix = !sh.normalMatrix;
            return true;
        case GLFW_KEY_G:
            sh.specularGuard = !sh.specularGuard;
            return true;
        case GLFW_KEY_L:
            s.scene.lightCubes = !s.scene.lightCubes;
            return true;
        case GLFW_KEY_P:
            s.animation.playing = !s.animation.playing;
            if (s.animation.playing) s.animation.onPath = true;
            return true;
        case GLFW_KEY_C:
            s.cameraMode = s.cameraMode == CameraMode::Fly ? CameraMode::Orbit : CameraMode::Fly;
            return true;
        case GLFW_KEY_M: {
            const MeshKind next =
                s.scene.objects[0].mesh == MeshKind::Cube ? MeshKind::Sphere : MeshKind::Cube;
            for (Object& o : s.scene.objects) o.mesh = next;
            return true;
        }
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
