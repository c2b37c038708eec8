// LabState: everything the lab's panel edits. The renderer reads only its Scene.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "exercise/exercise.h"
#include "exercise/line_finding.h"
#include "exercise/verdicts.h"
#include "image/image.h"
#include "lab/camera_controller.h"
#include "reference/pixel_ledger.h"
#include "scene/scene.h"

namespace phonglab {

// Exercise 1: the light on its sin/cos path, with a clock that can run, pause and be scrubbed.
struct LightAnimationState {
    bool onPath = false;  // the light follows the path (scene.time is set) at `time`
    bool playing = false;
    float speed = 1.0f;  // seconds of path per second
    double time = 0.0;
};

struct LabViewState {
    bool showPanel = true;
    bool showHelp = false;
    bool msaa = false;
    bool vsync = true;
};

// What the inspect tool found this frame: the point's pixel, its ledger from the CPU reference
// and from the GL shader (the figures of `phonglab explain`), and the specular factor's lobe.
struct InspectReport {
    int x = 0, y = 0;  // the view's pixel, from the top-left
    PixelLedger cpu;
    PixelLedger gpu;
    double maxDifference = 0.0;
    // In view space (exercise 3): what the shader uses there, from the CPU reference.
    struct ViewSpace {
        PixelLedger ledger;
        glm::vec3 lightPosition{0.0f};  // light 0, moved by the view matrix
        glm::vec3 viewPos{0.0f};        // (0, 0, 0): the camera is the origin
        glm::mat3 normalMatrix{1.0f};   // transpose(inverse(mat3(view * model)))
    };
    std::optional<ViewSpace> viewSpace;
    // The learner's program's colour at the pixel, when it draws the objects: the figures
    // above are the chapter's model (the CPU reference), this is what the program made.
    std::optional<Rgba8> yours;
};

// The learner's program line by line at the inspected pixel (exercise/line_analysis.h): made when
// a point is picked or the program rebuilt, not each frame (an analysis draws dozens of probes).
struct LineTable {
    int x = -1, y = -1;
    std::string unavailable;  // why there is none, or empty
    std::vector<VariableRow> variables;
    int points = 0;  // the pixels matched over
};

// The Exercise section's last check of the learner's program, as the panel shows it.
struct ExerciseStatus {
    bool running = false;
    int checks = 0;     // checks finished so far
    bool done = false;  // a check has finished (the fields below are its)
    bool passed = false;
    std::string verdict;    // "passed: 16 of 16 scenes within the thresholds (...)"
    std::string constants;  // "ambient 0.1, diffuse 1, ..."
    std::string diagnosis;  // the diagnosis in words, empty when it passed
    std::string pixel;      // the worst pixel: yours beside the expected ledger
    std::string line;       // the first wrong line of the learner's code in words, or empty
    std::vector<SceneVerdict> scenes;
    std::vector<std::string> hints;
    std::string error;  // why no check could run (the program did not build)
};

struct LabStats {
    double cpuFrameMs = 0.0;   // swap to swap
    double gpuFrameMs = -1.0;  // scene draw, from timer queries; negative until known
    double fps = 0.0;
    long panelRedraws = 0;  // frames that drew the panel's triangles (else its texture)
    std::string renderer;
    std::string version;
    std::optional<InspectReport> inspect;  // the inspected point's figures, this frame
    std::optional<LineTable> lines;        // your program at the inspected pixel
    int shaderReloads = 0;                 // live shaders: saves picked up so far
    double shaderReloadMs = 0.0;           // the last one's rebuild
    std::string shaderError;               // the compiler's messages shown, empty when none
    // The learner's program draws with strengths and a shininess of its own (the Basic Lighting
    // chapter's constants in its source): the material's sliders do not reach it.
    bool programsOwnStrengths = false;
    ExerciseStatus exercise;
};

// A point on a surface, kept in its object's own coordinates, so that it stays on the surface
// while the light, the camera, the object and the parameters change.
struct InspectedPoint {
    std::size_t object = 0;
    glm::vec3 local{0.0f};
};

// The split view: left of the divider the scene as it is, right of it the same scene with
// other shading (a shorthand, a view, a mistake), or the amplified difference of the two.
struct SplitView {
    bool on = false;
    float divider = 0.5f;  // of the view's width
    Shading right = [] {
        Shading s;
        s.evaluate = Evaluate::Vertex;  // gouraud: exercise 4 beside phong
        return s;
    }();
    bool difference = false;  // the right shows |left - right| as a heat map
    float amplify = 4.0f;     // 1 to kMaxAmplify
    static constexpr float kMaxAmplify = 32.0f;
};

// One-shot requests from the panel or the keyboard, handled by the main loop.
struct LabRequests {
    bool screenshot = false;
    bool saveScene = false;
    bool copyCommand = false;
    bool reset = false;
    bool resetCamera = false;  // the chapter's camera, nothing else
    bool framePath = false;    // orbit camera framing exercise 1's light path
    bool cameraSet = false;    // the scene's camera was set (a preset): the controller takes it
    bool quit = false;
    std::optional<std::size_t> demo;  // open this demo scene (scene/demo_scene.h)
    bool sideView = false;            // into the inspected point's side view, or back
    // The Exercise section.
    bool useProgramFiles = false;  // draw with the two files in the fields (and watch them)
    bool dropProgram = false;      // back to phonglab's own shading
    bool checkExercise = false;    // check the program against the chosen exercise now
    bool showFailingScene =
        false;  // the last check's first failing scene, split with the reference
};

// The Exercise section's choices: the exercise the learner's program is checked against after
// each save (-1: none) and the file fields before they are used.
struct ExerciseChoice {
    int exercise = -1;  // into exerciseRows()
    std::string vertexField;
    std::string fragmentField;
};

struct LabState {
    Scene scene;
    LightAnimationState animation;
    LabViewState view;
    bool wireframe = false;
    CameraMode cameraMode = CameraMode::Fly;
    bool inspectTool = false;  // a left click on the view picks the inspected point
    SplitView split;
    ExerciseChoice exercise;
    std::optional<InspectedPoint> inspect;
    // In the side view: the camera it was entered from (the scene's viewer is that camera's
    // position meanwhile, so that the lighting and V stay as they were).
    std::optional<Camera> sideViewFrom;
    // The lights that followed that camera (the flashlight), held where they were meanwhile,
    // with their own position and direction to give back.
    struct HeldLight {
        std::size_t index;
        glm::vec3 position, direction;
    };
    std::vector<HeldLight> sideViewHeldLights;
    std::string lastScreenshot;
    std::string lastCommand;
    std::string lastSceneFile;
    std::string lastError;
    // What a switch just did when it did nothing visible ("G changes no pixel of this view").
    std::string lastNote;
    // The demo scene the note offers (the switch changed nothing here, the demo shows it).
    std::optional<std::size_t> noteDemo;
    // The shading before the switch the note is of: switched back to it, the note goes.
    std::optional<Shading> noteBefore;
    // Why a mesh or a map the panel asked for is not drawn (lab/mesh_check, lab/map_check);
    // empty when none.
    std::string meshError;
    std::string mapError;
};

}  // namespace phonglab
