// LabState: everything the lab's panel edits. The renderer reads only its Scene.
#pragma once

#include <string>

#include "app/camera_controller.h"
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

struct LabStats {
    double cpuFrameMs = 0.0;   // swap to swap
    double gpuFrameMs = -1.0;  // scene draw, from timer queries; negative until known
    double fps = 0.0;
    std::string renderer;
    std::string version;
};

// One-shot requests from the panel or the keyboard, handled by the main loop.
struct LabRequests {
    bool screenshot = false;
    bool saveScene = false;
    bool copyCommand = false;
    bool reset = false;
    bool quit = false;
};

struct LabState {
    Scene scene;
    LightAnimationState animation;
    LabViewState view;
    bool wireframe = false;
    CameraMode cameraMode = CameraMode::Fly;
    std::string lastScreenshot;
    std::string lastCommand;
    std::string lastSceneFile;
    std::string lastError;
};

}  // namespace phonglab
