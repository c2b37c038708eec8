// The web page's lab: one WebLab (the scene, the camera, the renderer on a WebGL2 canvas) that
// the C interface web/lab.js calls reads and changes; src/web's files share it.
#pragma once

#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "exercise/battery_images.h"
#include "exercise/grade.h"
#include "exercise/line_analysis.h"
#include "exercise/line_json.h"
#include "exercise/report_json.h"
#include "exercise/starters.h"
#include "gl/gl_api.h"
#include "gl/gl_error.h"
#include "gl/gl_features.h"
#include "gl/gpu_timer.h"
#include "image/heat_map.h"
#include "image/image_compare.h"
#include "image/map_source.h"
#include "image/texture_file.h"
#include "io/scene_file.h"
#include "lab/camera_controller.h"
#include "lab/key_bindings.h"
#include "lab/lab_controller.h"
#include "lab/lab_notes.h"
#include "lab/lab_state.h"
#include "lab/map_check.h"
#include "lab/panel_sections.h"
#include "lab/view_pointer.h"
#include "lighting/map_texels.h"
#include "reference/inspect_arrows.h"
#include "reference/pixel_ledger.h"
#include "render/gpu_ledger.h"
#include "render/image_blitter.h"
#include "render/learner_program.h"
#include "render/learner_trace.h"
#include "render/render_image.h"
#include "render/scene_renderer.h"
#include "scene/demo_scene.h"
#include "scene/scene_flags.h"
#include "scene/scene_json.h"
#include "scene/scene_query.h"
#include "scene/scene_schema.h"
#include "scene/usage_error.h"
#include "util/allocation_counter.h"
#include "util/json_text.h"

namespace phonglab::web {

// The page's own parameters: not the scene's.
constexpr std::string_view kPageKeys[] = {"hide-panel"};

struct WebLab {
    EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = 0;
    gl::GlFeatures features;
    LabState state;
    std::optional<CameraController> camera;
    ViewPointer pointer;  // the left button on the canvas (lab/view_pointer.h)
    std::array<bool, keycode::kKeyCount> held{};  // the keys down (pl_held), by lab/key_codes.h
    std::unique_ptr<SceneRenderer> renderer;
    std::unique_ptr<gl::GpuTimer> gpuTimer;  // where the browser has the timer extension
    std::vector<QueryError> errors;          // the URL's, then the last set's
    std::string pageJson = "{}";
    std::string drawError;
    OverlayLines overlays;              // the inspected point's arrows, from its last ledger
    std::vector<LabelledArrow> arrows;  // the same, for the page's thick arrows and letters
    double cpuFrameMs = 0.0;
    std::vector<unsigned char> pixels;
    // The learner's program from the page's editors: it draws the lit objects while set.
    std::optional<LearnerProgram> learner;
    // Its traced programs for the line-by-line analysis (render/learner_trace.h), built with it.
    std::optional<LearnerTrace> trace;
    std::string text;  // what the last string-returning call returned
    Scene splitScene;  // the split's right half: the scene with its other shading
    std::unique_ptr<ImageBlitter> blitter;  // the split's heat map, made when first shown
    MapCheck mapCheck;  // lab/map_check: a map the page cannot read keeps the last good one
    // Read once at start: the same every frame.
    std::string rendererText, versionText;
    // Why render would refuse the scene as drawn, worked out when the scene may have changed
    // (every call but the frame's), not each frame.
    std::string refused;
    // GL's error flags are sticky: read every kErrorCheckFrames frames, and on the frame after
    // any change, rather than a round trip to the browser's GPU process every frame.
    int framesUnchecked = 0;
    // What the page reads each frame, in place (a Float64Array over the wasm memory): no JSON
    // and no allocation on either side. Its order is web/lab.js's FRAME_STATUS.
    struct FrameStatus {
        double width = 0, height = 0;
        double flags = 0;  // FrameFlag bits
        double splitDivider = 0;
        double time = 0;
        double cpuMs = 0, gpuMs = -1;
        // Bumped by every call that may change what pl_status says in words (the shading, a
        // note, an error): the page reads pl_status again only then.
        double textVersion = 0;
    } frameStatus;
};

enum FrameFlag : int {
    kSplitFlag = 1,
    kInspectToolFlag = 2,
    kSideViewFlag = 4,
    kAnimatingFlag = 8,
    kOnPathFlag = 16,
    kWireframeFlag = 32,
    kFlyFlag = 64,
};
constexpr int kErrorCheckFrames = 60;

// The page's one lab.
WebLab& lab();

// The inspected pixel's GL ledger, on the page's context (lab/lab_controller.h's inspectPoint).
inline auto glLedger() {
    return [](const Scene& world, int x, int y, const PixelLedger& cpu) {
        return gpuLedger(*lab().renderer, world, x, y, cpu);
    };
}

// The frame status's figures from the state now.
void updateFrameStatus(WebLab& l);

// Held by every call that may change the scene or the state: when it ends, what changes only
// then is worked out again, and the page told (textVersion).
struct Touch {
    Touch() = default;
    Touch(const Touch&) = delete;
    Touch& operator=(const Touch&) = delete;
    ~Touch();
};

// Keeps `s` as what the last string-returning call returned, for the page to read.
const char* give(std::string s);

// The page reads no files: an OBJ mesh (from the URL, the panel or a scene file) is refused
// with this, rather than failing at every frame.
extern const char* const kNoObjFiles;
bool usesMeshFiles(const Scene& s);

// The canvas sized to the scene's image.
void resizeCanvas();

nlohmann::json vec(const glm::vec3& v);

}  // namespace phonglab::web
