// Key table and one-shot key handling.
#include "lab/key_bindings.h"

#include <array>
#include <string>

#include "lab/key_codes.h"
#include "lab/lab_controller.h"
#include "lighting/term_view.h"
#include "scene/demo_scene.h"
#include "scene/light_path_view.h"

namespace phonglab {

namespace {
// "term view: lit, ambient, ..., uv, diffuse-map, ...": every view of the term views' table.
const std::string& termViewKeyText() {
    static const std::string text = [] {
        std::string t = "term view, in turn:";
        for (std::size_t i = 0; i < kTermViewNames.size(); ++i) {
            t += (i == 0 ? " " : ", ") + std::string(kTermViewNames[i]);
        }
        return t;
    }();
    return text;
}
}  // namespace

std::span<const KeyBinding> keyBindings() {
    static const std::array<KeyBinding, 27> table = {{
        {"W / S", "move forward / back (fly)"},
        {"A / D", "move left / right (fly)"},
        {"Space / Left Ctrl", "move up / down (fly)"},
        {"Shift (held)", "move 4x faster"},
        {"Right mouse drag", "look around (fly)"},
        {"Left mouse drag", "orbit the target (orbit)"},
        {"Scroll", "zoom, fov 1-90 (fly) / dolly (orbit)"},
        {"C", "switch fly / orbit camera"},
        {"1 2 3 4 5", "shading: phong, gouraud, blinn, flat, custom (--custom FILE.glsl)"},
        {"V", "lighting space: world / view"},
        {"N", "use the normal matrix on / off"},
        {"G", "specular guard on / off"},
        {"T", termViewKeyText()},
        {"X", "next classic mistake (none, no-normal-matrix, reversed-light, ...)"},
        {"I", "inspect tool: a left click on the 3D view picks the point"},
        {"O",
         "side view of the inspected point's arrows (the lighting still from your camera); "
         "again: back"},
        {"B", "split view: the right of the divider with other shading (the panel says which)"},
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
    // The defaults, and still the learner's program: a reset is of the scene, not their work.
    const std::optional<LearnerShaderFiles> program = state.scene.program;
    state.scene = Scene{};
    state.scene.program = program;
    state.scene.width = w;
    state.scene.height = h;
    state.animation = LightAnimationState{};
    state.wireframe = false;
    state.inspect.reset();
    state.lastScreenshot.clear();
    state.lastCommand.clear();
    state.lastSceneFile.clear();
    state.lastError.clear();
    state.lastNote.clear();
    state.noteDemo.reset();
    state.noteBefore.reset();
    state.sideViewFrom.reset();
    state.sideViewHeldLights.clear();
}

void openDemoScene(LabState& state, std::size_t demo) {
    resetToChapterDefaults(state);
    Scene s = demoScene(demo);
    s.width = state.scene.width;
    s.height = state.scene.height;
    s.program = state.scene.program;
    state.scene = std::move(s);
    const DemoSceneInfo& d = kDemoScenes.at(demo);
    state.lastNote = std::string(kDemoPrefix) + std::string(d.name) + ": " + std::string(d.shows) +
                     ". Press " + std::string(d.keys) + " to see it.";
}

void resetCamera(LabState& state) {
    state.scene.camera = Camera{};
    state.lastCommand.clear();
}

void framePath(LabState& state) {
    state.scene.camera = lightPathCamera(state.scene);
    state.cameraMode = CameraMode::Orbit;
    state.scene.lightPath = true;
    state.lastCommand.clear();
}

std::span<const ExerciseGuide> exerciseGuides() {
    static constexpr std::array<ExerciseGuide, 4> guides = {{
        {"1: move the light with sin/cos",
         "P plays the path; the panel's light_path switch (or the button 'frame the light path') "
         "draws it; the time slider scrubs it"},
        {"2: vary the strengths and shininess",
         "the Materials sliders; T to the ambient, diffuse, specular and spec-base views; I and a "
         "click to inspect a point: its ledger and specular lobe follow the sliders"},
        {"3: Phong in view space",
         "V switches the space: the image stays, the inspected figures show what the shader "
         "uses there (the light moved by the view matrix, viewPos at the origin)"},
        {"4: Gouraud, and why the cube looks wrong",
         "2 for gouraud; the edges switch shows the seam on the diagonal; T shows each term per "
         "vertex; I and a click give the Gouraud error at a point"},
    }};
    return guides;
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
    if ((mods & keycode::kModControl) != 0) {
        if (key != keycode::kS) return false;
        r.saveScene = true;
        return true;
    }
    Shading& sh = s.scene.shading;
    switch (key) {
        case keycode::kDigit1:
        case (keycode::kDigit1 + 1):
        case (keycode::kDigit1 + 2):
        case (keycode::kDigit1 + 3):
        case (keycode::kDigit1 + 4):
            shorthand(s, key - keycode::kDigit1);
            return true;
        case keycode::kV:
            sh.space =
                sh.space == LightingSpace::World ? LightingSpace::View : LightingSpace::World;
            return true;
        case keycode::kT:
            sh.view = next(sh.view, kTermViewNames);
            return true;
        case keycode::kX:
            sh.mistake = next(sh.mistake, kMistakeNames);
            return true;
        case keycode::kI:
            s.inspectTool = !s.inspectTool;
            return true;
        case keycode::kO:
            r.sideView = true;
            return true;
        case keycode::kB:
            toggleSplit(s);
            return true;
        case keycode::kN:
            sh.normalMatrix = !sh.normalMatrix;
            return true;
        case keycode::kG:
            sh.specularGuard = !sh.specularGuard;
            return true;
        case keycode::kL:
            s.scene.lightCubes = !s.scene.lightCubes;
            return true;
        case keycode::kP:
            togglePlay(s);
            return true;
        case keycode::kC:
            s.cameraMode = s.cameraMode == CameraMode::Fly ? CameraMode::Orbit : CameraMode::Fly;
            return true;
        case keycode::kM: {
            // Cube and sphere in turn, at their default densities; normals and crease stay.
            const MeshShape next = s.scene.objects[0].mesh.shape == MeshShape::Cube
                                       ? MeshShape::Sphere
                                       : MeshShape::Cube;
            for (Object& o : s.scene.objects) {
                o.mesh.shape = next;
                o.mesh.segments = o.mesh.minorSegments = 0;
                o.mesh.path.clear();
            }
            return true;
        }
        case keycode::kK:
            r.copyCommand = true;
            return true;
        case keycode::kR:
            r.reset = true;
            return true;
        case keycode::kTab:
            s.view.showPanel = !s.view.showPanel;
            return true;
        case keycode::kF1:
            s.view.showHelp = !s.view.showHelp;
            return true;
        case keycode::kF12:
            r.screenshot = true;
            return true;
        case keycode::kEscape:
            r.quit = true;
            return true;
        default:
            return false;
    }
}

}  // namespace phonglab
