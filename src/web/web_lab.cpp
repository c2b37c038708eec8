// The lab in a web page: one WebLab (the scene, the camera, the renderer on a WebGL2 canvas)
// behind a small C interface that web/lab.js calls. The page's HTML panel is made from the
// schema this exports; every value it sets goes through the same flag tables as the command
// line, and the renderer is the desktop's SceneRenderer on WebGL2 (GLSL ES 3.00).
#include "web/web_lab.h"

#include "lighting/learner_lights.h"

namespace phonglab::web {

WebLab& lab() {
    static WebLab l;
    return l;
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

Touch::~Touch() {
    WebLab& l = lab();
    l.mapCheck.check(l.state);
    l.refused = refusedAsDrawn(l.state);
    l.framesUnchecked = kErrorCheckFrames;  // the next frame's errors are read
    ++l.frameStatus.textVersion;
    updateFrameStatus(l);
}

const char* give(std::string s) {
    lab().text = std::move(s);
    return lab().text.c_str();
}

const char* const kNoObjFiles =
    "OBJ files are not read by the web page; it draws the built-in shapes (cube, sphere, torus, "
    "plane, each with its density, e.g. sphere:64)";

bool usesMeshFiles(const Scene& s) {
    return std::any_of(s.objects.begin(), s.objects.end(),
                       [](const Object& o) { return o.mesh.shape == MeshShape::File; });
}

void resizeCanvas() {
    const Scene& s = lab().state.scene;
    emscripten_set_canvas_element_size("#canvas", s.width, s.height);
}

nlohmann::json vec(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}

namespace {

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

}  // namespace

// Each light as Multiple lights' program names it (dirLight, pointLights[0], ...), as the
// desktop panel names it.
std::vector<std::string> lightNames(const Scene& s) {
    const std::vector<LightKind> kinds = lightKinds(s);
    std::vector<std::string> names;
    for (std::size_t i = 0; i < kinds.size(); ++i) names.push_back(learnerLightName(kinds, i));
    return names;
}

}  // namespace phonglab::web

using namespace phonglab;
using namespace phonglab::web;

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
        {"light_names", lightNames(s)},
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
