// The lab in a web page: one WebLab (the scene, the camera, the renderer on a WebGL2 canvas)
// behind a small C interface that web/lab.js calls. The page's HTML panel is made from the
// schema this exports; every value it sets goes through the same flag tables as the command
// line, and the renderer is the desktop's SceneRenderer on WebGL2 (GLSL ES 3.00).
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

namespace phonglab {
namespace {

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

WebLab& lab() {
    static WebLab l;
    return l;
}

// The inspected pixel's GL ledger, on the page's context (lab/lab_controller.h's inspectPoint).
auto glLedger() {
    return [](const Scene& world, int x, int y, const PixelLedger& cpu) {
        return gpuLedger(*lab().renderer, world, x, y, cpu);
    };
}

// The frame status's figures from the state now.
void updateFrameStatus(WebLab& l) {
    WebLab::FrameStatus& f = l.frameStatus;
    const LabState& st = l.state;
    f.width = st.scene.width;
    f.height = st.scene.height;
    f.flags = (st.split.on ? kSplitFlag : 0) | (st.inspectTool ? kInspectToolFlag : 0) |
              (st.sideViewFrom ? kSideViewFlag : 0) | (st.animation.playing ? kAnimatingFlag : 0) |
              (st.animation.onPath ? kOnPathFlag : 0) | (st.wireframe ? kWireframeFlag : 0) |
              (st.cameraMode == CameraMode::Fly ? kFlyFlag : 0);
    f.splitDivider = st.split.divider;
    f.time = st.animation.time;
    f.cpuMs = l.cpuFrameMs;
    f.gpuMs = l.gpuTimer ? l.gpuTimer->lastMs() : -1.0;
}

// Held by every call that may change the scene or the state: when it ends, what changes only
// then is worked out again, and the page told (textVersion).
struct Touch {
    Touch() = default;
    Touch(const Touch&) = delete;
    Touch& operator=(const Touch&) = delete;
    ~Touch() {
        WebLab& l = lab();
        l.mapCheck.check(l.state);
        l.refused = refusedAsDrawn(l.state);
        l.framesUnchecked = kErrorCheckFrames;  // the next frame's errors are read
        ++l.frameStatus.textVersion;
        updateFrameStatus(l);
    }
};

const char* give(std::string s) {
    lab().text = std::move(s);
    return lab().text.c_str();
}

nlohmann::json errorsJson() {
    nlohmann::json out = nlohmann::json::array();
    for (const QueryError& e : lab().errors) {
        out.push_back({{"parameter", e.parameter}, {"message", e.message}});
    }
    return out;
}

std::string widgetName(Widget w) {
    switch (w) {
        case Widget::Slider:
            return "slider";
        case Widget::LogSlider:
            return "log-slider";
        case Widget::Drag:
            return "drag";
        case Widget::Color:
            return "color";
        case Widget::Radio:
            return "radio";
        case Widget::Combo:
            return "combo";
        case Widget::Checkbox:
            return "checkbox";
        case Widget::None:
            break;
    }
    return "text";
}

// The page reads no files: an OBJ mesh (from the URL, the panel or a scene file) is refused
// with this, rather than failing at every frame.
constexpr const char* kNoObjFiles =
    "OBJ files are not read by the web page; it draws the built-in shapes (cube, sphere, torus, "
    "plane, each with its density, e.g. sphere:64)";

bool usesMeshFiles(const Scene& s) {
    return std::any_of(s.objects.begin(), s.objects.end(),
                       [](const Object& o) { return o.mesh.shape == MeshShape::File; });
}

// Sets `flag` to `value` on the scene through the command line's tables; the message if not.
std::optional<std::string> setFlag(const std::string& flag, const std::string& value) {
    WebLab& l = lab();
    GivenFlags given;
    if (flag == "--light") {
        // The whole list, one light a line: the panel's light list.
        std::vector<std::string> lights;
        std::size_t start = 0;
        while (start <= value.size()) {
            std::size_t end = value.find('\n', start);
            if (end == std::string::npos) end = value.size();
            if (end > start) lights.push_back(value.substr(start, end - start));
            start = end + 1;
        }
        given[flag] = lights;
    } else {
        given[flag] = {value};
    }
    try {
        Scene next = applyFlags(l.state.scene, given);
        if (usesMeshFiles(next)) return "--mesh \"" + value + "\": " + std::string(kNoObjFiles);
        l.state.scene = std::move(next);
    } catch (const UsageError& e) {
        return std::string(e.what());
    }
    if (flag == "--camera" || flag == "--target" || flag == "--fov") {
        l.camera->reset(l.state.scene.camera);
        l.camera->setMode(l.state.cameraMode);
    }
    if (flag == "--time") {
        l.state.animation.onPath = l.state.scene.time.has_value();
        l.state.animation.time = l.state.scene.time.value_or(0.0);
    }
    return std::nullopt;
}

// The panel section a flag's row is in (lab/panel_sections.h): the scene's own by the lab model,
// a light's, a material's and an object's (their help says "light 0's", ...) in theirs.
std::string_view sectionOf(const SceneFlagInfo& f) {
    PanelSection section = PanelSection::Lights;
    if (f.flag == "--shading") section = PanelSection::Shading;
    if (f.flag == "--material") section = PanelSection::Materials;  // the table's entry
    if (f.flag == "--preset") section = PanelSection::View;  // the seed's or LearnOpenGL's view
    for (const Param<Scene>& p : sceneParams()) {
        if (&p.spec == f.spec) section = sceneParamSection(p.group, p.spec.key);
    }
    if (f.help.starts_with("material 0's")) section = PanelSection::Materials;
    if (f.help.starts_with("object 0's")) section = PanelSection::Objects;
    return panelSection(section).name;
}

// The split view, as the desktop lab draws it: right of the divider the same scene with the
// split's shading, drawn over the left one's pixels there, or the two images' difference as a
// heat map.
void drawSplit(const DrawDescription& left) {
    WebLab& l = lab();
    // Assigned, not made: its lists keep their storage from frame to frame.
    l.splitScene = l.state.scene;
    l.splitScene.shading = l.state.split.right;
    const PixelRect region = splitRegion(l.state);
    const DrawDescription right = DrawDescription{}.withWireframe(l.state.wireframe);
    if (l.state.split.difference) {
        const Image a = renderImage(*l.renderer, l.state.scene, left);
        const Image b = renderImage(*l.renderer, l.splitScene, right);
        if (!l.blitter) l.blitter = std::make_unique<ImageBlitter>();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        l.blitter->blit(heatMap(a, b, l.state.split.amplify), region, region.x, 0);
    } else {
        l.renderer->draw(l.splitScene, DrawDescription(right).inRegion(region));
    }
}

nlohmann::json vec(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}

// A ledger's figures by name, in the order the page lists them: the lab panel's (its keys kept
// in order, not sorted).
nlohmann::ordered_json ledgerJson(const PixelLedger& p) {
    nlohmann::ordered_json out = {{"position", vec(p.position)},
                                  {"normal (interpolated)", vec(p.normalInterpolated)},
                                  {"N", vec(p.normal)},
                                  {"colour", vec(p.colorUnclamped)}};
    nlohmann::ordered_json lights = nlohmann::ordered_json::array();
    for (const LightLedger& l : p.lights) {
        nlohmann::ordered_json light = nlohmann::ordered_json::object();
        for (const std::string_view label : kLightLedgerShownOrder) {
            for (const LightLedgerField& f : kLightLedgerFields) {
                if (f.label != label) continue;
                light[std::string(f.label)] = f.vector != nullptr
                                                  ? nlohmann::ordered_json(vec(l.*f.vector))
                                                  : nlohmann::ordered_json(l.*f.scalar);
            }
        }
        lights.push_back(light);
    }
    out["lights"] = lights;
    if (p.maps) {
        out["maps"] = {{"uv", {p.maps->uv.x, p.maps->uv.y}},
                       {"level of detail", p.maps->levelOfDetail},
                       {"diffuse texel", vec(p.maps->texels.diffuse)},
                       {"specular texel", vec(p.maps->texels.specular)},
                       {"emission texel", vec(p.maps->texels.emission)}};
    }
    return out;
}

void resizeCanvas() {
    const Scene& s = lab().state.scene;
    emscripten_set_canvas_element_size("#canvas", s.width, s.height);
}

}  // namespace
}  // namespace phonglab

using namespace phonglab;

extern "C" {

// Makes the WebGL2 context on #canvas and the scene of `query` (the page's URL query); 0 on
// success, else the reason is in pl_fatal().
EMSCRIPTEN_KEEPALIVE int pl_init(const char* query) {
    countAllocations(true);  // the page's one thread: pl_allocations counts from here
    const Touch touch;
    WebLab& l = lab();
    QueryScene q = sceneFromQuery(query, kPageKeys);
    l.errors = std::move(q.errors);
    if (usesMeshFiles(q.scene)) {
        for (Object& o : q.scene.objects) {
            if (o.mesh.shape == MeshShape::File) o.mesh = MeshSpec{};
        }
        l.errors.push_back({"mesh", kNoObjFiles});
    }
    nlohmann::json page = nlohmann::json::object();
    for (const auto& [k, v] : q.page) page[k] = v;
    l.pageJson = jsonText(page);
    l.state.scene = q.scene;
    l.state.animation.onPath = q.scene.time.has_value();
    l.state.animation.time = q.scene.time.value_or(0.0);
    l.camera.emplace(q.scene.camera);

    EmscriptenWebGLContextAttributes attrs;
    emscripten_webgl_init_context_attributes(&attrs);
    attrs.majorVersion = 2;
    attrs.minorVersion = 0;
    attrs.depth = EM_TRUE;
    attrs.stencil = EM_FALSE;
    attrs.antialias = EM_FALSE;  // as `render`: one sample a pixel, comparable with the reference
    attrs.alpha = EM_FALSE;
    attrs.preserveDrawingBuffer = EM_TRUE;  // screenshots and the tests read the last frame
    l.context = emscripten_webgl_create_context("#canvas", &attrs);
    if (l.context <= 0) {
        l.drawError = "this browser gives no WebGL2 context";
        return 1;
    }
    emscripten_webgl_make_context_current(l.context);
    // Float colour targets: the pixel ledger's GL figures (render/gpu_ledger.h).
    emscripten_webgl_enable_extension(l.context, "EXT_color_buffer_float");
    try {
        l.features = gl::queryFeatures();
        l.rendererText = gl::rendererString();
        l.versionText = gl::versionString();
        l.renderer = std::make_unique<SceneRenderer>();
        if (l.features.timerQueries) {
            emscripten_webgl_enable_extension(l.context, "EXT_disjoint_timer_query_webgl2");
            l.gpuTimer = std::make_unique<gl::GpuTimer>();
        }
    } catch (const std::exception& e) {
        l.drawError = e.what();
        return 1;
    }
    resizeCanvas();
    return 0;
}

EMSCRIPTEN_KEEPALIVE const char* pl_fatal() {
    return lab().drawError.c_str();
}

// The URL's (and the last set's) errors: [{parameter, message}].
EMSCRIPTEN_KEEPALIVE const char* pl_errors() {
    return give(jsonText(errorsJson()));
}

// The panel's sections in the lab model's order (lab/panel_sections.h): [{name, title}].
EMSCRIPTEN_KEEPALIVE const char* pl_sections() {
    nlohmann::json out = nlohmann::json::array();
    for (const PanelSectionRow& r : kPanelSections) {
        out.push_back({{"name", std::string(r.name)}, {"title", std::string(r.title)}});
    }
    return give(jsonText(out));
}

// The page's own parameters from the URL: {"hide-panel": "1"}.
EMSCRIPTEN_KEEPALIVE const char* pl_page() {
    return lab().pageJson.c_str();
}

// Every scene flag: its name (the flag without dashes), shape, help, widget, range, choices
// and current values, for the panel.
EMSCRIPTEN_KEEPALIVE const char* pl_schema() {
    const Scene& s = lab().state.scene;
    nlohmann::json out = nlohmann::json::array();
    for (const SceneFlagInfo& f : sceneFlags()) {
        nlohmann::json p = {{"name", f.flag.substr(2)},   {"section", std::string(sectionOf(f))},
                            {"shape", f.shape},           {"help", f.help},
                            {"repeatable", f.repeatable}, {"values", flagValues(s, f.flag)}};
        if (f.spec != nullptr) {
            p["widget"] = widgetName(f.spec->widget);
            p["key"] = std::string(f.spec->key);
            p["lo"] = f.spec->lo;
            p["hi"] = f.spec->hi;
            p["panelLo"] = f.spec->panelLo;
            p["panelHi"] = f.spec->panelHi;
            nlohmann::json choices = nlohmann::json::array();
            for (const std::string_view c : f.spec->choices) choices.push_back(std::string(c));
            p["choices"] = choices;
        } else if (f.flag == "--shading") {
            p["widget"] = "radio";
            if (const auto name = shorthandOf(s.shading)) p["values"] = {std::string(*name)};
            nlohmann::json choices = nlohmann::json::array();
            for (const ShadingShorthand& h : kShadingShorthands)
                choices.push_back(std::string(h.name));
            p["choices"] = choices;
        } else {
            p["widget"] = f.flag == "--light" ? "lights" : "none";
        }
        out.push_back(std::move(p));
    }
    return give(jsonText(out));
}

// Every scene flag's current values alone, in pl_schema's order: what the panel reads after a
// change (the schema's names, help and ranges are read once, at start).
EMSCRIPTEN_KEEPALIVE const char* pl_values() {
    const Scene& s = lab().state.scene;
    nlohmann::json out = nlohmann::json::array();
    for (const SceneFlagInfo& f : sceneFlags()) {
        if (f.spec == nullptr && f.flag == "--shading") {
            const auto name = shorthandOf(s.shading);
            out.push_back(name ? nlohmann::json::array({std::string(*name)})
                               : nlohmann::json(flagValues(s, f.flag)));
        } else {
            out.push_back(flagValues(s, f.flag));
        }
    }
    return give(jsonText(out));
}

// Sets one parameter (its name without dashes) through the schema: "" when taken, else the
// message, which is also kept in pl_errors().
EMSCRIPTEN_KEEPALIVE const char* pl_set(const char* name, const char* value) {
    const Touch touch;
    WebLab& l = lab();
    const std::string n = name;
    std::erase_if(l.errors, [&](const QueryError& e) { return e.parameter == n; });
    const auto error = setFlag("--" + n, value);
    if (error) {
        l.errors.push_back({n, *error});
        // A map the page cannot read is refused before it reaches the scene: its slot keeps
        // what it had, and the map's problem is said as the window says it (lab/map_check).
        for (std::size_t k = 0; k < kMapSlotNames.size(); ++k) {
            if (n == std::string(kMapSlotNames[k]) + "-map") {
                l.state.mapError = mapProblem(0, k, value);
            }
        }
        return give(*error);
    }
    if (n == "size") resizeCanvas();
    return give("");
}

// The `phonglab render` command that draws what the canvas shows.
EMSCRIPTEN_KEEPALIVE const char* pl_command() {
    const Scene& s = lab().state.scene;
    if (auto c = renderCommandFor(s, "phonglab.png")) return give(*c);
    return give("phonglab render --scene phonglab-scene.json -o phonglab.png");
}

// The query that gives the scene back (a link to it).
EMSCRIPTEN_KEEPALIVE const char* pl_query() {
    return give(queryFor(lab().state.scene));
}

// The scene file (the same JSON as `--scene` reads).
EMSCRIPTEN_KEEPALIVE const char* pl_scene_json() {
    return give(sceneJsonText(lab().state.scene));
}

// Opens a scene file's text: "" when it is taken, else the message (file:line).
EMSCRIPTEN_KEEPALIVE const char* pl_load_scene(const char* text, const char* name) {
    const Touch touch;
    WebLab& l = lab();
    try {
        Scene s = parseSceneText(text, name);
        if (usesMeshFiles(s)) return give(std::string(name) + ": " + kNoObjFiles);
        l.state.scene = std::move(s);
        l.camera->reset(l.state.scene.camera);
        l.state.animation.onPath = l.state.scene.time.has_value();
        l.state.animation.time = l.state.scene.time.value_or(0.0);
        resizeCanvas();
        return give("");
    } catch (const std::exception& e) {
        return give(e.what());
    }
}

// A key press (GLFW's key codes, which web/lab.js maps from the DOM's): the desktop lab's
// one-shot keys. Bits: 1 it meant something, 2 screenshot, 4 copy the command, 8 save the scene
// (the page does those), 16 the side view turned on or off (O: the page shows the new ledger).
EMSCRIPTEN_KEEPALIVE int pl_key(int key, int mods) {
    const Touch touch;
    WebLab& l = lab();
    LabRequests requests;
    const Shading before = l.state.scene.shading;
    const bool used = applyKeyPress(key, l.state, requests, mods);
    noteSwitchChange(l.state, before, [&](const Scene& was, const Scene& is) {
        const std::size_t n =
            pixelsOver(renderImage(*l.renderer, was), renderImage(*l.renderer, is), 0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return n;
    });
    if (requests.reset) resetToChapterDefaults(l.state);
    if (requests.resetCamera) resetCamera(l.state);
    if (requests.framePath) framePath(l.state);
    if (requests.reset || requests.resetCamera || requests.framePath) {
        l.camera->reset(l.state.scene.camera);
        resizeCanvas();
    }
    if (requests.sideView) {
        // The ledger of the point now, as the desktop lab has it from its last frame.
        const Inspection found = inspectPoint(l.state, builtInMesh, glLedger());
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        toggleSideView(l.state, found.report ? &found.report->cpu : nullptr);
        l.camera->reset(l.state.scene.camera);
    }
    l.camera->setMode(l.state.cameraMode);
    return (used ? 1 : 0) | (requests.screenshot ? 2 : 0) | (requests.copyCommand ? 4 : 0) |
           (requests.saveScene ? 8 : 0) | (requests.sideView ? 16 : 0);
}

// The lab's key table, for the page's help: [{keys, action}].
EMSCRIPTEN_KEEPALIVE const char* pl_keys() {
    nlohmann::json out = nlohmann::json::array();
    for (const KeyBinding& k : keyBindings()) {
        out.push_back({{"keys", std::string(k.keys)}, {"action", std::string(k.action)}});
    }
    return give(jsonText(out));
}

// One frame: the camera's input (held keys and the pointer's buttons, as the desktop lab reads
// them), the light's clock, then the draw. Returns 0, or 1 when the draw failed (pl_fatal says
// why). A steady frame allocates nothing (tests/web: pl_allocations) and asks the browser's GPU
// process nothing it must wait for.
EMSCRIPTEN_KEEPALIVE int pl_frame(double dt, int buttons, float lookDx, float lookDy,
                                  float scroll) {
    WebLab& l = lab();
    const auto start = std::chrono::steady_clock::now();
    CameraInput in;
    applyHeldKeys(in, [&](int key) { return l.held[static_cast<std::size_t>(key)]; });
    // Flying, the right button looks; orbiting, the left one turns in a drag of the view's own
    // (the lab model's pointer says which: not the divider's, nor the inspect tool's click).
    const bool fly = l.state.cameraMode == CameraMode::Fly;
    in.looking = l.pointer.looks(l.state.cameraMode, (buttons & (fly ? 2 : 1)) != 0);
    in.lookDx = lookDx;
    in.lookDy = lookDy;
    in.scroll = scroll;
    l.camera->setMode(l.state.cameraMode);
    l.camera->setFov(l.state.scene.camera.fovDegrees);
    if (l.camera->update(in, dt)) l.state.scene.camera = l.camera->camera();
    advanceLightClock(l.state, dt);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    try {
        if (l.gpuTimer) l.gpuTimer->begin();
        DrawDescription d =
            DrawDescription{}.withWireframe(l.state.wireframe).withOverlays(l.overlays);
        if (l.learner) d = d.withProgram(*l.learner);
        l.renderer->draw(l.state.scene, d);
        if (l.state.split.on) drawSplit(d);
        if (l.gpuTimer) l.gpuTimer->end();
        // An error stays said until a frame whose errors were read comes back clean.
        if (++l.framesUnchecked >= kErrorCheckFrames) {
            l.framesUnchecked = 0;
            gl::checkGlError("drawing the scene");
            if (!l.drawError.empty()) {
                l.drawError.clear();
                ++l.frameStatus.textVersion;
            }
        }
    } catch (const std::exception& e) {
        l.drawError = e.what();
        ++l.frameStatus.textVersion;
        return 1;
    }
    l.cpuFrameMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    updateFrameStatus(l);
    return 0;
}

// A key went down (`down` 1) or up (0), as the window's GLFW reports it (lab/key_codes.h); the
// held ones fly the camera each frame (applyHeldKeys). A code of -1 lets every key go (the page
// lost the focus).
EMSCRIPTEN_KEEPALIVE void pl_held(int key, int down) {
    WebLab& l = lab();
    if (key < 0) {
        l.held.fill(false);
    } else if (key < keycode::kKeyCount) {
        l.held[static_cast<std::size_t>(key)] = down != 0;
    }
}

// The frame status (WebLab::FrameStatus), where it lies in the wasm memory: the page reads it
// in place each frame.
EMSCRIPTEN_KEEPALIVE const double* pl_frame_status() {
    static_assert(sizeof(WebLab::FrameStatus) == 8 * sizeof(double), "web/lab.js's FRAME_STATUS");
    return &lab().frameStatus.width;
}

// How many C++ allocations the page has made (util/allocation_counter): the web tests hold a
// steady frame to none.
EMSCRIPTEN_KEEPALIVE double pl_allocations() {
    return static_cast<double>(allocationCount());
}

// The split view: on or off, the right side's shading shorthand ("gouraud"), and the divider
// (0..1 of the width). "" when taken, else the message.
EMSCRIPTEN_KEEPALIVE const char* pl_split(int on, const char* shorthand, double divider) {
    const Touch touch;
    SplitView& split = lab().state.split;
    const std::string name = shorthand;
    if (!name.empty()) {
        const auto it = std::find_if(kShadingShorthands.begin(), kShadingShorthands.end(),
                                     [&](const ShadingShorthand& h) { return h.name == name; });
        if (it == kShadingShorthands.end()) return give("no shading shorthand " + name);
        split.right = lab().state.scene.shading;
        applyShorthand(split.right, *it);
    }
    split.on = on != 0;
    setDivider(lab().state, divider);
    return give("");
}

// Opens demo scene `name` (scene/demo_scene.h: "guard", ...) in place of the scene, its size
// kept, as the window's "open demo" button does; "" then, else the names it takes.
EMSCRIPTEN_KEEPALIVE const char* pl_demo(const char* name) {
    const Touch touch;
    WebLab& l = lab();
    std::string names;
    for (std::size_t i = 0; i < kDemoScenes.size(); ++i) {
        if (kDemoScenes[i].name == name) {
            openDemoScene(l.state, i);
            l.camera->reset(l.state.scene.camera);
            l.camera->setMode(l.state.cameraMode);
            resizeCanvas();
            return give("");
        }
        names += (names.empty() ? "" : ", ") + std::string(kDemoScenes[i].name);
    }
    return give("no demo scene " + std::string(name) + "; the demos are " + names);
}

// The split's right half as the difference of the two halves' images (1), amplified
// `amplify` times (1 to SplitView::kMaxAmplify), or the right side's shading (0).
EMSCRIPTEN_KEEPALIVE void pl_split_difference(int on, double amplify) {
    const Touch touch;
    SplitView& split = lab().state.split;
    split.difference = on != 0;
    split.amplify =
        static_cast<float>(std::clamp(amplify, 1.0, static_cast<double>(SplitView::kMaxAmplify)));
}

// The inspect tool's click: the object point under pixel (x, y) (from the top-left), kept in
// its object's coordinates so that it stays on the surface. 1 when an object is there.
EMSCRIPTEN_KEEPALIVE int pl_pick(int x, int y);

// The left button on the canvas, as the desktop lab's window reads it (lab/view_pointer.h):
// `action` 0 pressed, 1 moved (the button down), 2 released, at (x, y) of the view's pixels.
// Returns 1 when a release was the inspect tool's click and picked a point, 2 when it picked
// nothing, else 0.
EMSCRIPTEN_KEEPALIVE int pl_pointer(int action, double x, double y) {
    const Touch touch;
    WebLab& l = lab();
    const ViewPoint at{x, y};
    if (action == 0) {
        l.pointer.press(l.state, at);
    } else if (action == 1) {
        l.pointer.move(l.state, at);
    } else if (const auto click = l.pointer.release(l.state, at)) {
        if (!l.state.inspectTool) return 0;
        return pl_pick(static_cast<int>(click->x), static_cast<int>(click->y)) == 1 ? 1 : 2;
    }
    return 0;
}

EMSCRIPTEN_KEEPALIVE int pl_pick(int x, int y) {
    const Touch touch;
    WebLab& l = lab();
    try {
        if (const auto p = pickObjectPoint(l.state.scene, x, y)) {
            l.state.inspect = InspectedPoint{p->object, p->local};
            return 1;
        }
    } catch (const std::exception& e) {
        l.drawError = e.what();
    }
    return 0;
}

// The inspected point's pixel ledger now, as the desktop lab's panel shows it: {x, y, cpu, gl,
// max_difference} in world space, the CPU reference's and the GL shader's figures side by side;
// {} when nothing is inspected or the point is out of view. Its arrows are drawn from then on.
EMSCRIPTEN_KEEPALIVE const char* pl_inspect() {
    // No Touch: the ledger changes nothing the status says, and the page asks for it twice a
    // second while a point is inspected.
    WebLab& l = lab();
    l.overlays = {};
    l.arrows.clear();
    const Inspection found = inspectPoint(l.state, builtInMesh, glLedger());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const std::string error = !found.referenceError.empty() ? found.referenceError : found.glError;
    if (!error.empty()) return give(jsonText(nlohmann::json{{"error", error}}));
    if (!found.report) return give("{}");
    const InspectReport& r = *found.report;
    l.overlays.onTop = inspectArrows(r.cpu);
    l.arrows = labelledArrows(r.cpu);
    return give(jsonText(nlohmann::ordered_json{{"x", r.x},
                                                {"y", r.y},
                                                {"cpu", ledgerJson(r.cpu)},
                                                {"gl", ledgerJson(r.gpu)},
                                                {"max_difference", r.maxDifference}}));
}

// The inspected point's arrows on the canvas now, as the desktop lab draws them over its view
// (3 pixels wide, each letter just past its tip, in its colour): [{label, from, tip, at,
// colour}], the canvas's pixels from the top-left; [] when nothing is inspected.
EMSCRIPTEN_KEEPALIVE const char* pl_arrows() {
    const WebLab& l = lab();
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const ScreenArrow& a : screenArrows(l.state.scene, l.arrows)) {
        const glm::vec3 c = vectorColour(a.vector) * 255.0f;
        char colour[8];
        std::snprintf(colour, sizeof colour, "#%02x%02x%02x", static_cast<int>(std::lround(c.x)),
                      static_cast<int>(std::lround(c.y)), static_cast<int>(std::lround(c.z)));
        out.push_back(
            {{"label", std::string(1, kVectorColours[static_cast<std::size_t>(a.vector)].label)},
             {"from", {a.from.x, a.from.y}},
             {"tip", {a.tip.x, a.tip.y}},
             {"at", {a.label.x, a.label.y}},
             {"colour", colour}});
    }
    return give(jsonText(out));
}

// What the panel shows beside the controls: the state the keys change, and the figures.
EMSCRIPTEN_KEEPALIVE const char* pl_status() {
    const WebLab& l = lab();
    const Scene& s = l.state.scene;
    nlohmann::json out = {
        {"width", s.width},
        {"height", s.height},
        {"shading", describe(s.shading)},
        {"camera_mode", l.state.cameraMode == CameraMode::Fly ? "fly" : "orbit"},
        {"camera", {s.camera.position.x, s.camera.position.y, s.camera.position.z}},
        {"wireframe", l.state.wireframe},
        {"split", l.state.split.on},
        {"inspect_tool", l.state.inspectTool},
        {"side_view", l.state.sideViewFrom.has_value()},
        {"note", l.state.lastNote},
        {"note_demo", l.state.noteDemo ? std::string(kDemoScenes[*l.state.noteDemo].name) : ""},
        {"map_error", l.state.mapError},
        {"mesh_error", l.state.meshError},
        {"split_difference", l.state.split.difference},
        {"split_amplify", l.state.split.amplify},
        {"refused", l.refused},
        {"split_divider", l.state.split.divider},
        {"split_shading", std::string(shorthandOf(l.state.split.right).value_or(""))},
        {"animating", l.state.animation.playing},
        {"on_path", l.state.animation.onPath},
        {"time", l.state.animation.time},
        {"cpu_ms", l.cpuFrameMs},
        {"gpu_ms", l.gpuTimer ? l.gpuTimer->lastMs() : -1.0},
        {"renderer", l.rendererText},
        {"version", l.versionText},
        {"error", l.drawError},
    };
    return give(jsonText(out));
}

// The editors' program: both texts built (GLSL 330 core as the chapter writes it, made
// 300 es), drawing the lit objects from the next frame; "" then, else the compiler's message
// ("vertex shader:12:5: ..." and the line). Both empty: back to phonglab's shading. A program
// that does not build leaves the last good one drawing.
EMSCRIPTEN_KEEPALIVE const char* pl_program(const char* vertex, const char* fragment) {
    const Touch touch;
    WebLab& l = lab();
    const std::string v = vertex, f = fragment;
    if (v.empty() && f.empty()) {
        l.learner.reset();
        return give("");
    }
    try {
        l.learner.emplace(LearnerProgram::fromSource({"vertex shader", "fragment shader"}, v, f,
                                                     /*es=*/true));
        std::string warnings;
        for (const std::string& w : l.learner->warnings()) warnings += "warning: " + w + "\n";
        return give(warnings);
    } catch (const std::exception& e) {
        return give(e.what());
    }
}

// The exercises `check` grades, in the command line's order: [{name, meaning}].
EMSCRIPTEN_KEEPALIVE const char* pl_exercises() {
    nlohmann::json out = nlohmann::json::array();
    for (const ExerciseRow& r : exerciseRows()) {
        out.push_back({{"name", std::string(r.name)}, {"meaning", std::string(r.meaning)}});
    }
    return give(jsonText(out));
}

// The exercise's starter files, as `phonglab exercise start` writes them: {vertex, fragment}.
EMSCRIPTEN_KEEPALIVE const char* pl_starter(const char* exercise) {
    const auto e = exerciseNamed(exercise);
    if (!e) return give("{}");
    const ExerciseStarter s = exerciseStarter(*e);
    return give(jsonText(
        nlohmann::json{{"vertex", std::string(s.vertex)}, {"fragment", std::string(s.fragment)}}));
}

// `phonglab check EXERCISE` on the editors' program: the same battery drawn here (WebGL2), the
// same grading against the CPU reference, the same JSON as `check --json` (no render commands:
// the page has no files); {"error"} when there is nothing to check.
EMSCRIPTEN_KEEPALIVE const char* pl_check(const char* exercise) {
    const Touch touch;
    WebLab& l = lab();
    const auto e = exerciseNamed(exercise);
    if (!e) {
        return give(
            jsonText(nlohmann::json{{"error", "no exercise \"" + std::string(exercise) +
                                                  "\"; expected one of " + exerciseListText()}}));
    }
    if (!l.learner) {
        return give(jsonText(
            nlohmann::json{{"error", "no program to check: build your two shaders first (Run)"}}));
    }
    try {
        const std::vector<BatteryScene> battery = exerciseBattery(*e);
        const std::vector<Image> yours = drawBattery(*l.renderer, *l.learner, battery);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        // The browser's sampler weighs texels more coarsely than llvmpipe's: see gradeExercise.
        const CheckReport r = gradeExercise(*e, battery, yours, std::nullopt,
                                            {l.learner->vertexText(), l.learner->fragmentText()},
                                            /*coarseWeights=*/true);
        return give(jsonText(checkReportJson(r, {})));
    } catch (const std::exception& ex) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return give(jsonText(nlohmann::json{{"error", ex.what()}}));
    }
}

// A lighting map the reader opened on the page, decoded by the browser (RGBA, rows top first, as
// stb_image gives a file's): kept under the file's name, which a map parameter then names. ""
// when taken, else why not.
EMSCRIPTEN_KEEPALIVE const char* pl_map(const char* name, int width, int height,
                                        const unsigned char* rgba) {
    const Touch touch;
    if (width < 1 || height < 1 || width > kMaxTextureSide || height > kMaxTextureSide) {
        return give(std::string(name) + ": is " + std::to_string(width) + "x" +
                    std::to_string(height) + "; a map's sides are 1 to " +
                    std::to_string(kMaxTextureSide) + " pixels");
    }
    if (rgba == nullptr) return give(std::string(name) + ": out of memory for its pixels");
    try {
        Image image(width, height);
        std::copy_n(rgba, static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4,
                    image.bytes());
        registerMap(name, std::move(image));
    } catch (const std::bad_alloc&) {
        return give(std::string(name) + ": out of memory for its mip levels (" +
                    std::to_string(width) + "x" + std::to_string(height) + ")");
    }
    return give("");
}

// Waits for the frame drawn: reads one pixel back (a browser's glFinish need not wait).
EMSCRIPTEN_KEEPALIVE void pl_sync() {
    unsigned char pixel[4];
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
}

// The canvas's pixels as RGBA, rows top first: what the tests compare with the reference.
EMSCRIPTEN_KEEPALIVE unsigned char* pl_read_pixels() {
    WebLab& l = lab();
    const Scene& s = l.state.scene;
    const std::size_t row = static_cast<std::size_t>(s.width) * 4;
    std::vector<unsigned char> flipped(row * static_cast<std::size_t>(s.height));
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
    l.pixels.resize(flipped.size());
    for (int y = 0; y < s.height; ++y) {
        std::copy_n(flipped.data() + static_cast<std::size_t>(s.height - 1 - y) * row, row,
                    l.pixels.data() + static_cast<std::size_t>(y) * row);
    }
    return l.pixels.data();
}

}  // extern "C"
