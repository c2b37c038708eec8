// The lab's window, main loop and the actions its panel and keys request.
#include "app/lab_app.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>
#include <vector>

// GLFW must not include GL headers of its own: libepoxy provides GL.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <epoxy/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/lab_panel.h"
#include "app/panel_cache.h"
#include "exercise/exercise_runner.h"
#include "exercise/expected_scene.h"
#include "exercise/line_analysis.h"
#include "exercise/report_text.h"
#include "gl/gl_error.h"
#include "gl/gpu_timer.h"
#include "gl/render_state.h"
#include "image/heat_map.h"
#include "image/image_compare.h"
#include "image/map_source.h"
#include "image/png_io.h"
#include "io/mesh_library.h"
#include "io/scene_file.h"
#include "lab/camera_controller.h"
#include "lab/key_bindings.h"
#include "lab/key_codes.h"
#include "lab/lab_controller.h"
#include "lab/lab_notes.h"
#include "lab/lab_state.h"
#include "lab/map_check.h"
#include "lab/mesh_check.h"
#include "lab/view_pointer.h"
#include "lighting/vector_colours.h"
#include "platform/file_watcher.h"
#include "platform/lab_window.h"
#include "reference/inspect_arrows.h"
#include "render/gpu_ledger.h"
#include "render/image_blitter.h"
#include "render/learner_program.h"
#include "render/learner_trace.h"
#include "render/render_image.h"
#include "render/scene_renderer.h"
#include "scene/demo_scene.h"
#include "scene/material_table.h"
#include "scene/parameter.h"
#include "scene/scene_flags.h"
#include "util/frame_stats.h"

namespace phonglab {

// The lab model's key codes are GLFW's (lab/key_codes.h).
static_assert(keycode::kDigit1 == GLFW_KEY_1 && keycode::kDigit1 + 4 == GLFW_KEY_5);
static_assert(keycode::kB == GLFW_KEY_B && keycode::kX == GLFW_KEY_X && keycode::kS == GLFW_KEY_S);
static_assert(keycode::kEscape == GLFW_KEY_ESCAPE && keycode::kTab == GLFW_KEY_TAB);
static_assert(keycode::kF1 == GLFW_KEY_F1 && keycode::kF12 == GLFW_KEY_F12);
static_assert(keycode::kModControl == GLFW_MOD_CONTROL);
static_assert(keycode::kW == GLFW_KEY_W && keycode::kA == GLFW_KEY_A && keycode::kD == GLFW_KEY_D);
static_assert(keycode::kSpace == GLFW_KEY_SPACE && keycode::kLeftControl == GLFW_KEY_LEFT_CONTROL);
static_assert(keycode::kLeftShift == GLFW_KEY_LEFT_SHIFT &&
              keycode::kRightShift == GLFW_KEY_RIGHT_SHIFT && GLFW_KEY_LAST < keycode::kKeyCount);

namespace {

using Clock = std::chrono::steady_clock;

// Dear ImGui's context and backends, torn down in the right order.
class ImGuiSession {
  public:
    explicit ImGuiSession(LabWindow& window) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // never litter the user's folder with imgui.ini
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window.handle(), /*install_callbacks=*/true);
        ImGui_ImplOpenGL3_Init("#version 330 core");
    }
    ~ImGuiSession() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;
};

// phonglab-DATE-TIME.EXT in the current folder, never one that exists already.
std::filesystem::path stampedPath(const std::string& extension) {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    std::filesystem::path p = std::string("phonglab-") + stamp + extension;
    for (int n = 2; std::filesystem::exists(p); ++n) {
        p = std::string("phonglab-") + stamp + "-" + std::to_string(n) + extension;
    }
    return std::filesystem::absolute(p);
}

// The window is the view plus the panel's column, so that the view is the --size asked for.
WindowConfig windowConfig(const LabOptions& o) {
    const int panel = o.hidePanel ? 0 : static_cast<int>(kPanelWidth);
    return {o.scene.width + panel, o.scene.height, "phonglab — basic lighting", o.msaa,
            o.frames > 0 ? false : o.vsync};
}

RendererOptions rendererOptions(const LabOptions& o) {
    RendererOptions r;
    r.path = o.path;
    return r;
}

CameraInput cameraInput(const LabWindow& w, const InputEvents& e, bool keyboardFree, bool mouseFree,
                        CameraMode mode) {
    CameraInput in;
    if (keyboardFree) applyHeldKeys(in, [&](int key) { return w.keyDown(key); });
    if (mouseFree) {
        const int button =
            mode == CameraMode::Fly ? GLFW_MOUSE_BUTTON_RIGHT : GLFW_MOUSE_BUTTON_LEFT;
        in.looking = w.mouseButtonDown(button);
        in.lookDx = static_cast<float>(e.cursorDx);
        in.lookDy = static_cast<float>(e.cursorDy);
        in.scroll = static_cast<float>(e.scrollY);
    }
    return in;
}

// The lab's shaders: the --shader-dir folder, else PHONGLAB_SHADER_DIR's or the built-in ones,
// with the --custom file as the custom lighting function.
ShaderLibrary labShaders(const LabOptions& o) {
    ShaderLibrary library = o.shaderDir.empty() ? ShaderLibrary::fromEnvironment()
                                                : ShaderLibrary(std::filesystem::path(o.shaderDir));
    if (!o.custom.empty()) library.setFile("custom_light.glsl", o.custom);
    return library;
}

// A file as the watcher names it: absolute, normalised.
std::filesystem::path watchedName(const std::filesystem::path& p) {
    return std::filesystem::absolute(p).lexically_normal();
}

// Live shaders watch the shader folder, the custom file's folder and the learner's program's
// folders; nothing else is watched.
std::optional<FileWatcher> labWatcher(const LabOptions& o) {
    std::vector<std::filesystem::path> folders;
    if (!o.shaderDir.empty()) folders.push_back(watchedName(o.shaderDir));
    if (!o.custom.empty()) folders.push_back(watchedName(o.custom).parent_path());
    if (o.scene.program) {
        folders.push_back(watchedName(o.scene.program->vertex).parent_path());
        folders.push_back(watchedName(o.scene.program->fragment).parent_path());
    }
    if (folders.empty()) return std::nullopt;
    std::optional<FileWatcher> w(std::in_place);
    for (const auto& f : folders) w->watch(f);  // a folder given twice is watched once
    return w;
}

class Lab {
  public:
    explicit Lab(const LabOptions& o)
        : options_(o),
          startMeshes_(printWarnings(meshes_.load(o.scene))),  // a bad file: before any window
          window_(windowConfig(o)),
          imgui_(window_),
          renderer_(labShaders(o), rendererOptions(o), meshes_.source()),
          watcher_(labWatcher(o)),
          camera_(o.scene.camera) {
        meshCheck_.accept(o.scene);
        object0Mesh_ = meshes_.get(o.scene.objects[0].mesh);
        state_.scene = o.scene;
        state_.view.showPanel = !o.hidePanel;
        state_.view.msaa = o.msaa;
        state_.view.vsync = window_.vsync();
        state_.animation.onPath = o.animate || o.scene.time.has_value();
        state_.animation.playing = o.animate;
        state_.animation.time = o.scene.time.value_or(0.0);
        // Shader errors now, and no stall at the first switch of evaluate, normals, space or
        // specular model: compileAll builds those 16 variants for the scene's lights, lighting
        // model, view, mistake and guard, and the light cube, edge and line programs. Another
        // model (custom), view, mistake or guard setting still compiles when first drawn.
        renderer_.compileAll(o.scene);
        if (o.scene.program) {
            state_.exercise.vertexField = o.scene.program->vertex;
            state_.exercise.fragmentField = o.scene.program->fragment;
            buildLearner();
        }
        state_.exercise.exercise = o.exercise;
        checkWanted_ = o.exercise >= 0;
        stats_.renderer = gl::rendererString();
        stats_.version = gl::versionString();
        softwareRenderer_ = stats_.renderer.find("llvmpipe") != std::string::npos ||
                            stats_.renderer.find("softpipe") != std::string::npos;
        // Only for a software renderer: its swap is a copy that never waits for the display,
        // as the part's is, while a GPU's swap paces the frames (and copying the panel's
        // picture costs it nothing). Not with MSAA, whose resolve is the swap's.
        presentPart_ =
            o.partialPresent && softwareRenderer_ && window_.canPresentPart() && !window_.hasMsaa();
        if (const char* f = std::getenv("PHONGLAB_LAYOUT_FILE")) layoutFile_ = f;
    }

    int run() {
        auto last = Clock::now();
        std::vector<double> frameMs;
        while (!window_.shouldClose()) {
            // --- input -------------------------------------------------------------------
            const InputEvents events = window_.poll();
            int fbWidth = 0, fbHeight = 0;
            window_.framebufferSize(fbWidth, fbHeight);
            if (!aspectRatio(fbWidth, fbHeight)) {  // minimised: sleep, do not divide by zero
                window_.waitEvents();
                last = Clock::now();
                continue;
            }
            // The view is the window less the panel's column; the scene's size is the view's,
            // so the copied command and F12 reproduce what is on screen.
            const int panel = state_.view.showPanel ? static_cast<int>(kPanelWidth) : 0;
            state_.scene.width = std::max(1, fbWidth - panel);
            state_.scene.height = fbHeight;
            const auto now = Clock::now();
            const double dt = std::chrono::duration<double>(now - last).count();
            last = now;

            // --- update ------------------------------------------------------------------
            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            const ImGuiIO& io = ImGui::GetIO();
            LabRequests requests;
            const Shading before = state_.scene.shading;
            if (!io.WantCaptureKeyboard) {
                for (std::size_t i = 0; i < events.keysPressed.size(); ++i) {
                    applyKeyPress(events.keysPressed[i], state_, requests, events.keyMods[i]);
                }
            }
            if (noteSwitchChange(state_, before, [&](const Scene& was, const Scene& is) {
                    return pixelsOver(renderImage(renderer_, was), renderImage(renderer_, is), 0);
                })) {
                std::cout << "phonglab: " << state_.lastNote << std::endl;
            }
            // Keys fly the camera only while the pointer is over the 3D view and no panel field
            // has the keyboard: Ctrl+click on a slider, or typing, never moves the view.
            // Ctrl+S saves; it must not also fly the camera down and back.
            const bool ctrl =
                window_.keyDown(GLFW_KEY_LEFT_CONTROL) || window_.keyDown(GLFW_KEY_RIGHT_CONTROL);
            const bool saving = ctrl && window_.keyDown(GLFW_KEY_S);
            // The left button first: a drag that takes the divider never turns the camera, and
            // with the inspect tool a click picks while a drag still turns it.
            const std::vector<ViewPoint> clicks = followLeftButton(events, panel);
            updateCamera(events, dt, !io.WantCaptureKeyboard && !io.WantCaptureMouse && !saving,
                         !io.WantCaptureMouse || pointer_.kind() == ViewGestureKind::Camera);
            updateAnimation(dt);
            reloadChangedShaders();
            updateExercise();
            if (state_.inspectTool) pick(clicks);
            layout_.clear();
            refused_ = refusedAsDrawn(state_);
            const ImDrawList* panelList = nullptr;
            WidgetLayout* const layout = layoutFile_.empty() ? nullptr : &layout_;
            if (state_.view.showPanel) {
                panelList = drawPanel(state_, stats_, requests,
                                      PanelContext{window_.hasMsaa(), layout,
                                                   object0Mesh_ ? std::optional(normalMatrixFigure_(
                                                                      state_.scene, object0Mesh_))
                                                                : std::nullopt,
                                                   refused_});
            }
            checkMeshesAndMaps();
            drawShaderErrors();
            labelView();
            drawHelpOverlay(state_, PanelContext{window_.hasMsaa(), layout, std::nullopt, {}});
            applyViewSettings();

            // --- draw --------------------------------------------------------------------
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glViewport(0, 0, fbWidth, fbHeight);
            const OverlayLines overlays = updateInspection();
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glViewport(0, 0, fbWidth, fbHeight);
            // The whole window at once (the panel's column is drawn over): a clear of the view
            // alone, beside the panel, is a drawn quad in llvmpipe, a whole one next to free.
            gl::openForClear();
            const glm::vec3 bg = drawnBackground(state_.scene, objectsDraw());
            glClearColor(bg.x, bg.y, bg.z, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            // Where the window can show part of its back buffer, the panel's column is left to
            // what the window shows while the panel stands (PanelCache::render); else its
            // picture is copied in now, under whatever the frame draws over it.
            const bool exposed = window_.takeExposed();
            if (state_.view.showPanel && options_.panelCache && !presentPart_) {
                panelCache_.showLast(fbHeight);
            }
            gpuTimer_.begin();
            try {
                renderer_.draw(
                    state_.scene,
                    objectsDraw().at({panel, 0}).withOverlays(overlays).alreadyCleared());
                if (state_.split.on) drawSplit(panel);
                drawError_.clear();
            } catch (const std::runtime_error& e) {
                // Live shaders: a variant first asked for while a file is broken (or an include
                // is missing) has no last good build to show; the error is shown instead, until
                // a save fixes it.
                if (!watcher_) throw;
                drawError_ = e.what();
            }
            gpuTimer_.end();
            glViewport(0, 0, fbWidth, fbHeight);
            if (requests.screenshot) saveScreenshot(state_.scene);
            ImGui::Render();
            PanelPresent shown = PanelPresent::Whole;
            if (options_.panelCache) {
                const PanelColumn column = !presentPart_ ? PanelColumn::Copied
                                           : exposed     ? PanelColumn::LostByWindow
                                                         : PanelColumn::KeptByWindow;
                shown = panelCache_.render(*ImGui::GetDrawData(), panelList, kPanelWidth, column);
            } else {
                ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            }
            if (shown == PanelPresent::ViewAlone) {
                window_.presentPart(panel, 0, fbWidth - panel, fbHeight);
                ++viewAloneFrames_;
            } else {
                window_.swapBuffers();
            }
            limitFrameRate(now);

            // --- bookkeeping -------------------------------------------------------------
            recordFrame(dt);
            ++framesDrawn_;
            handleRequests(requests);
            if (!layoutFile_.empty()) writeLayout();
            if (options_.frames > 0) {
                if (framesRun_ > 0) frameMs.push_back(dt * 1000.0);  // swap to swap
                if (++framesRun_ > options_.frames) break;
            }
        }
        if (options_.frames > 0) {
            const FrameStats s = summarize(frameMs);
            std::printf(
                "frames %d median %.3f ms p95 %.3f ms panel drawn %ld times, the view shown "
                "alone %ld times\n",
                options_.frames, s.medianMs, s.p95Ms, panelCache_.redraws(), viewAloneFrames_);
        }
        return 0;
    }

  private:
    // Live shaders: the files saved since the last frame, rebuilt into the programs using them.
    void reloadChangedShaders() {
        if (!watcher_) return;
        std::vector<std::string> names;
        bool programSaved = false;
        for (const auto& path : watcher_->changes()) {
            if (state_.scene.program &&
                (watchedName(path) == watchedName(state_.scene.program->vertex) ||
                 watchedName(path) == watchedName(state_.scene.program->fragment))) {
                programSaved = true;
                continue;
            }
            const auto name = renderer_.shaders().nameOf(path);
            if (name && renderer_.usesShaderFile(*name)) names.push_back(*name);
        }
        if (programSaved) {
            const auto start = Clock::now();
            buildLearner();
            stats_.shaderReloadMs =
                std::chrono::duration<double, std::milli>(Clock::now() - start).count();
            ++stats_.shaderReloads;
            std::cout << "phonglab: reloaded your program ("
                      << static_cast<int>(stats_.shaderReloadMs) << " ms)"
                      << (learnerError_.empty() ? "" : ": errors") << std::endl;
            checkWanted_ = learnerError_.empty() && state_.exercise.exercise >= 0;
        }
        if (names.empty()) return;
        const auto start = Clock::now();
        const std::size_t touched = renderer_.reloadShaders(names);
        glFinish();  // the rebuild's cost, not hidden in the next frame's
        stats_.shaderReloadMs =
            std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        ++stats_.shaderReloads;
        std::cout << "phonglab: reloaded " << names.front() << (names.size() > 1 ? " and more" : "")
                  << " (" << touched << " programs, " << static_cast<int>(stats_.shaderReloadMs)
                  << " ms)" << (renderer_.shaderErrors().empty() ? "" : ": errors") << std::endl;
    }

    // The compiler's messages over the view, until the next save fixes them; the image under
    // them is the last good build's.
    // What the view shows when it is not the lit colour, named in its bottom-left corner (the
    // panel's menus may be scrolled away): the term view, the classic mistake, and whose program.
    void labelView() {
        stats_.programsOwnStrengths = drawingLearner() && learner_->ownStrengths();
        const Shading& sh = state_.scene.shading;
        std::string text;
        if (sh.view != TermView::Lit) {
            text = "term view: " + std::string(kTermViewNames[static_cast<std::size_t>(sh.view)]);
        }
        if (sh.mistake != Mistake::None) {
            text += (text.empty() ? "" : "; ") + std::string("mistake: ") +
                    std::string(kMistakeNames[static_cast<std::size_t>(sh.mistake)]);
        }
        if (drawingLearner()) text += (text.empty() ? "" : "; ") + std::string("your program");
        layout_.setState("view_label", text.empty() ? "none" : text);
        if (text.empty()) return;
        const float left = state_.view.showPanel ? kPanelWidth : 0.0f;
        const ImVec2 size = ImGui::CalcTextSize(text.c_str());
        const float bottom = static_cast<float>(state_.scene.height);
        const ImVec2 at(left + 8.0f, bottom - size.y - 10.0f);
        const ImVec2 end(at.x + size.x + 8.0f, at.y + size.y + 4.0f);
        ImDrawList* d = ImGui::GetBackgroundDrawList();
        d->AddRectFilled(at, end, IM_COL32(0, 0, 0, 180), 3.0f);
        d->AddText(ImVec2(at.x + 4.0f, at.y + 2.0f), IM_COL32(255, 230, 140, 255), text.c_str());
        if (!layoutFile_.empty()) layout_.recordRect("view/label", at.x, at.y, end.x, end.y);
    }

    void drawShaderErrors() {
        std::string text = renderer_.shaderErrors();
        if (!learnerError_.empty()) {
            text +=
                (text.empty() ? "" : "\n") + learnerError_ +
                (learner_ ? ""
                          : "\n(your program has not built yet: phonglab's own shading is drawn)");
        }
        if (!drawError_.empty() && text.find(drawError_) == std::string::npos) {
            text += (text.empty() ? "" : "\n") + drawError_;
        }
        stats_.shaderError = text;
        if (text.empty()) return;
        const float left = state_.view.showPanel ? kPanelWidth : 0.0f;
        ImGui::SetNextWindowPos(ImVec2(left + 10.0f, 10.0f), ImGuiCond_Always);
        ImGui::SetNextWindowSizeConstraints(ImVec2(200.0f, 0.0f), ImVec2(900.0f, 600.0f));
        ImGui::SetNextWindowBgAlpha(0.85f);
        ImGui::Begin("Shader error", nullptr,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing |
                         ImGuiWindowFlags_NoSavedSettings);
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f),
                           "The last good shaders are drawn; save a fix to rebuild.");
        ImGui::TextUnformatted(text.c_str());
        if (!layoutFile_.empty()) layout_.recordLastItem("shader error");
        ImGui::End();
    }

    void updateCamera(const InputEvents& e, double dt, bool keyboardFree, bool mouseFree) {
        camera_.setMode(state_.cameraMode);
        // The panel may have changed the fov; the wheel changes it from there.
        camera_.setFov(state_.scene.camera.fovDegrees);
        CameraInput in = cameraInput(window_, e, keyboardFree, mouseFree, state_.cameraMode);
        // The left button orbits only in a drag of the view's own: not one that took the
        // divider or started on the panel, nor a click of the inspect tool.
        in.looking = pointer_.looks(state_.cameraMode, in.looking);
        if (camera_.update(in, dt)) {
            state_.scene.camera = camera_.camera();
        }
    }

    int dividerX() const { return dividerColumn(state_); }

    // The left button's presses and releases this frame, in order, through the lab model's
    // pointer (the view's pixels: the panel's column left of them): a drag that took the divider
    // moves it. Returns the clicks (for the inspect tool).
    std::vector<ViewPoint> followLeftButton(const InputEvents& e, int panel) {
        const ImGuiIO& io = ImGui::GetIO();
        std::vector<ViewPoint> clicks;
        for (const InputEvents::LeftButton& b : e.leftButton) {
            const ViewPoint at{b.x - panel, b.y};
            if (!b.down) {
                if (const auto click = pointer_.release(state_, at)) clicks.push_back(*click);
                continue;
            }
            // ImGui's hover is of the frames before the press: where the pointer rested.
            pointer_.press(state_, at, io.WantCaptureMouse);
        }
        pointer_.move(state_, {e.cursorX - panel, e.cursorY});
        return clicks;
    }

    // Right of the divider: the scene with the split's shading, or the two images' difference.
    void drawSplit(int panel) {
        const int h = state_.scene.height;
        const int d = dividerX();
        // Assigned, not made: its lists keep their storage from frame to frame.
        splitScene_ = state_.scene;
        splitScene_.shading = state_.split.right;
        const Scene& right = splitScene_;
        const PixelRect region = splitRegion(state_);
        if (state_.split.difference) {
            const Image a = renderImage(renderer_, state_.scene, objectsDraw());
            const Image b =
                renderImage(renderer_, right, DrawDescription{}.withWireframe(state_.wireframe));
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            blitter_.blit(heatMap(a, b, state_.split.amplify), region, panel + d, 0);
        } else {
            renderer_.draw(
                right,
                DrawDescription{}.at({panel, 0}).inRegion(region).withWireframe(state_.wireframe));
        }
        // The divider itself, a line the pointer can take: behind the lab's windows (the shader
        // error box, the help), over the view.
        ImGui::GetBackgroundDrawList()->AddLine(
            ImVec2(static_cast<float>(panel + d), 0.0f),
            ImVec2(static_cast<float>(panel + d), static_cast<float>(h)),
            pointer_.kind() == ViewGestureKind::Divider ? IM_COL32(255, 220, 80, 255)
                                                        : IM_COL32(220, 220, 220, 200),
            2.0f);
    }

    // A left click on the view picks the point under it, kept in its object's coordinates.
    void pick(const std::vector<ViewPoint>& clicks) {
        for (const ViewPoint& c : clicks) {
            const int vx = static_cast<int>(c.x);
            const int vy = static_cast<int>(c.y);
            if (vx < 0 || vx >= state_.scene.width || vy < 0 || vy >= state_.scene.height) continue;
            try {
                if (const auto p = pickObjectPoint(state_.scene, vx, vy, meshes_.source())) {
                    state_.inspect = InspectedPoint{p->object, p->local};
                }
            } catch (const std::exception& error) {
                state_.meshError = error.what();
            }
        }
    }

    static int printWarnings(const std::vector<std::string>& warnings) {
        for (const std::string& w : warnings)
            std::fprintf(stderr, "phonglab: warning: %s\n", w.c_str());
        return static_cast<int>(warnings.size());
    }

    // The meshes and maps the panel asked for (lab/mesh_check, lab/map_check), then every
    // object's mesh asked for, so that none is dropped while the renderer or the inspection may
    // still want it (these are all built: no file is read here).
    void checkMeshesAndMaps() {
        printWarnings(meshCheck_.check(state_, meshes_));
        mapCheck_.check(state_);
        for (const Object& o : state_.scene.objects) (void)meshes_.get(o.mesh);
        object0Mesh_ = meshes_.get(state_.scene.objects[0].mesh);
        meshes_.dropUnused();
    }

    // The inspected point's figures for the panel and its arrows for the view, this frame:
    // the point stays on its surface, so its pixel follows the camera and the object.
    OverlayLines updateInspection() {
        OverlayLines out;
        stats_.inspect.reset();
        stats_.lines.reset();
        Inspection found =
            inspectPoint(state_, meshes_.source(),
                         [&](const Scene& world, int x, int y, const PixelLedger& cpu) {
                             return gpuLedger(renderer_, world, x, y, cpu);
                         });
        if (!found.referenceError.empty()) state_.meshError = found.referenceError;
        if (!found.glError.empty()) state_.lastError = found.glError;
        if (!found.report) return out;
        InspectReport& r = *found.report;
        const int x = r.x, y = r.y;
        if (state_.scene.shading.space == LightingSpace::View) {
            const LightingFrame f = lightingFrame(state_.scene);
            InspectReport::ViewSpace v;
            try {
                v.ledger = referenceLedger(state_.scene, x, y, meshes_.source());
            } catch (const std::exception& e) {
                state_.meshError = e.what();
            }
            v.lightPosition = f.lights[0].position;
            v.viewPos = f.viewPos;
            v.normalMatrix = f.objects.at(r.cpu.index).normalMatrix;
            r.viewSpace = v;
        }
        out.onTop = inspectArrows(r.cpu);  // the panel's own ledger, in world space
        labelArrows(r.cpu);
        // The learner's colour there: that pixel alone drawn with the program, offscreen (the
        // window's has the arrows over it).
        if (drawingLearner()) {
            try {
                r.yours = renderImage(renderer_, state_.scene, objectsDraw().inRegion({x, y, 1, 1}))
                              .at(x, y);
            } catch (const std::exception& e) {
                state_.lastError = e.what();
            }
            updateLineTable(x, y);
        }
        stats_.inspect = std::move(r);
        return out;
    }

    // Your program line by line at the inspected pixel: made again when the point is picked
    // anew or the program rebuilt (the point's pixel follows the camera; the table stays the
    // one of the click until then).
    void updateLineTable(int x, int y) {
        const bool samePoint = tablePoint_ && state_.inspect &&
                               tablePoint_->object == state_.inspect->object &&
                               tablePoint_->local == state_.inspect->local;
        if (!trace_ || (samePoint && tableBuild_ == learnerBuilds_ && lineTable_)) {
            stats_.lines = lineTable_;
            return;
        }
        tablePoint_ = state_.inspect;
        tableBuild_ = learnerBuilds_;
        LineTable t;
        t.x = x;
        t.y = y;
        try {
            const ExerciseStatus& ex = stats_.exercise;
            const LineAnalysis a =
                analyzeLines(renderer_, *trace_,
                             sceneRequest(state_.scene, *learner_, x, y, ex.done && ex.passed));
            t.unavailable = a.unavailable;
            t.variables = a.variables;
            t.points = a.points;
        } catch (const std::exception& e) {
            t.unavailable = e.what();
        }
        lineTable_ = std::move(t);
        stats_.lines = lineTable_;
    }

    // Each arrow thick enough to see on a big screen and its letter at its tip, over the view
    // (the 3D lines under them are a pixel wide; core GL has no wide lines).
    void labelArrows(const PixelLedger& ledger) {
        const float panel = state_.view.showPanel ? kPanelWidth : 0.0f;
        // Behind the lab's windows (F1's help over them), over the view.
        ImDrawList* d = ImGui::GetBackgroundDrawList();
        for (const ScreenArrow& a : screenArrows(state_.scene, labelledArrows(ledger))) {
            const glm::vec3 c = vectorColour(a.vector);
            const ImU32 colour =
                IM_COL32(static_cast<int>(c.x * 255.0f), static_cast<int>(c.y * 255.0f),
                         static_cast<int>(c.z * 255.0f), 255);
            d->AddLine(ImVec2(panel + a.from.x, a.from.y), ImVec2(panel + a.tip.x, a.tip.y), colour,
                       3.0f);
            const char label[2] = {kVectorColours[static_cast<std::size_t>(a.vector)].label, '\0'};
            const ImVec2 size = ImGui::CalcTextSize(label);
            // The letter just past the tip, on a dark box so that it reads on any surface.
            const ImVec2 at(panel + a.label.x - size.x * 0.5f, a.label.y - size.y * 0.5f);
            const ImVec2 end(at.x + size.x + 4.0f, at.y + size.y + 2.0f);
            d->AddRectFilled(at, end, IM_COL32(0, 0, 0, 170), 2.0f);
            d->AddText(ImVec2(at.x + 2.0f, at.y + 1.0f), colour, label);
            if (!layoutFile_.empty())
                layout_.recordRect(std::string("arrow/") + label, at.x, at.y, end.x, end.y);
        }
    }

    void updateAnimation(double dt) { advanceLightClock(state_, dt); }

    void applyViewSettings() {
        if (window_.hasMsaa()) gl::setMultisample(state_.view.msaa);
        if (options_.frames == 0 && state_.view.vsync != window_.vsync()) {
            window_.setVsync(state_.view.vsync);
        }
    }

    // Draws the frame again into an offscreen framebuffer, exactly as `phonglab render` does
    // (no MSAA, no panel), rather than reading the window, whose hidden pixels are undefined.
    void saveScreenshot(const Scene& frame) {
        try {
            // No wireframe: render's image (with the learner's program when it draws).
            const Image img = renderImage(
                renderer_, frame,
                drawingLearner() ? DrawDescription{}.withProgram(*learner_) : DrawDescription{});
            const auto path = stampedPath(".png");
            writePng(path, img);
            state_.lastScreenshot = path.string();
            state_.lastError.clear();
            std::cout << "phonglab: screenshot " << path.string() << std::endl;
        } catch (const std::exception& e) {
            state_.lastError = e.what();
            std::cerr << "phonglab lab: " << e.what() << std::endl;
        }
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        int w = 0, h = 0;
        window_.framebufferSize(w, h);
        glViewport(0, 0, w, h);
    }

    void handleRequests(const LabRequests& r) {
        if (r.saveScene) saveScene();
        if (r.copyCommand) {
            // Flags where flags can say the scene; else the scene file it saves now.
            if (auto command = renderCommandFor(state_.scene, "phonglab.png")) {
                state_.lastCommand = *command + inspectFlag();
            } else if (const auto file = saveScene()) {
                state_.lastCommand =
                    "phonglab render --scene " + *file + " -o phonglab.png" + inspectFlag();
            } else {
                return;
            }
            window_.setClipboard(state_.lastCommand);
            std::cout << "phonglab: copied " << state_.lastCommand << std::endl;
        }
        if (r.resetCamera || r.framePath || r.cameraSet) {
            if (r.resetCamera) resetCamera(state_);
            if (r.framePath) framePath(state_);
            camera_.reset(state_.scene.camera);
            camera_.setMode(state_.cameraMode);
        }
        if (r.sideView) {
            toggleSideView(state_, stats_.inspect ? &stats_.inspect->cpu : nullptr);
            camera_.reset(state_.scene.camera);
            camera_.setMode(state_.cameraMode);
        }
        if (r.demo) {
            openDemoScene(state_, *r.demo);
            camera_.reset(state_.scene.camera);
            camera_.setMode(state_.cameraMode);
            std::cout << "phonglab: " << state_.lastNote << std::endl;
        }
        if (r.reset) {
            resetToChapterDefaults(state_);
            camera_.reset(state_.scene.camera);
            camera_.setMode(state_.cameraMode);
        }
        if (r.useProgramFiles) useProgramFiles();
        if (r.dropProgram) {
            state_.scene.program.reset();
            learner_.reset();
            learnerError_.clear();
        }
        if (r.checkExercise) checkWanted_ = true;
        if (r.showFailingScene) showFailingScene();
        if (r.quit) window_.requestClose();
    }

    // --- your own program (the Exercise section) --------------------------------------------
    bool drawingLearner() const { return state_.scene.program && learner_; }

    // The objects' draw: the learner's program when it has built, else phonglab's shading.
    DrawDescription objectsDraw() const {
        DrawDescription d = DrawDescription{}.withWireframe(state_.wireframe);
        return drawingLearner() ? d.withProgram(*learner_) : d;
    }

    // Builds the scene's program; a failure keeps the last good build and shows the error.
    void buildLearner() {
        try {
            LearnerProgram p =
                LearnerProgram::build(*state_.scene.program, renderer_.shaders().es());
            for (const std::string& w : p.warnings())
                std::cerr << "phonglab: warning: " << w << '\n';
            // The traced programs for the line-by-line table, built as the program changes
            // (two more compiles), so that a click only draws the probes.
            trace_.emplace(
                LearnerTrace::build(*state_.scene.program, p.vertexText(), p.fragmentText()));
            learner_.emplace(std::move(p));
            learnerError_.clear();
            ++learnerBuilds_;
        } catch (const std::exception& e) {
            learnerError_ = e.what();
        }
    }

    void useProgramFiles() {
        const ExerciseChoice& e = state_.exercise;
        if (e.vertexField.empty() || e.fragmentField.empty()) {
            stats_.exercise.error = "give both files: your vertex and your fragment shader";
            return;
        }
        stats_.exercise.error.clear();
        state_.scene.program = LearnerShaderFiles{e.vertexField, e.fragmentField};
        learner_.reset();
        buildLearner();
        try {
            if (!watcher_) watcher_.emplace();
            watcher_->watch(watchedName(e.vertexField).parent_path());
            watcher_->watch(watchedName(e.fragmentField).parent_path());
        } catch (const std::exception& ex) {
            stats_.exercise.error = std::string("not watched: ") + ex.what();
        }
        checkWanted_ = learner_.has_value() && e.exercise >= 0;
    }

    // Takes a finished check, and starts the one asked for when none runs.
    void updateExercise() {
        ExerciseStatus& x = stats_.exercise;
        if (exercise_.poll()) {
            x.checks = exercise_.finished();
            if (const auto& r = exercise_.report()) {
                x.done = true;
                x.passed = r->passed;
                x.constants = constantsText(r->exercise, r->found);
                x.scenes = r->scenes;
                x.hints = r->hints;
                // A failing check's first wrong line, its probes drawn here (GL) with the
                // program the check drew.
                CheckReport withLine = *r;
                x.line.clear();
                if (!r->passed && r->diagnosis && trace_ && state_.scene.program) {
                    try {
                        addLineFinding(withLine, analyzeLines(renderer_, *trace_,
                                                              checkRequest(*r, exercise_.battery(),
                                                                           *state_.scene.program)));
                    } catch (const std::exception& e) {
                        x.error = e.what();
                    }
                    if (withLine.diagnosis->line)
                        x.line = lineFindingText(*withLine.diagnosis->line);
                }
                x.verdict = verdictText(withLine);
                x.diagnosis = withLine.diagnosis ? withLine.diagnosis->message : "";
                x.pixel = r->diagnosis ? pixelText(*r->diagnosis) : "";
            }
            if (!exercise_.error().empty()) x.error = exercise_.error();
        }
        x.running = exercise_.running();
        const int chosen = state_.exercise.exercise;
        if (!checkWanted_ || exercise_.running() || chosen < 0 || !drawingLearner()) return;
        checkWanted_ = false;
        exercise_.start(Exercise(static_cast<std::size_t>(chosen)), renderer_, *learner_);
        x.running = exercise_.running();
        if (!exercise_.error().empty()) x.error = exercise_.error();
    }

    // The last check's first failing scene in the view: its camera, light and object, with the
    // constants found, split between your program (left) and phonglab's reference shading.
    void showFailingScene() {
        const auto& r = exercise_.report();
        if (!r) return;
        for (std::size_t i = 0; i < r->scenes.size(); ++i) {
            if (r->scenes[i].passed) continue;
            Scene s = expectedScene(r->exercise, exercise_.battery()[i], r->found);
            s.program = state_.scene.program;
            s.width = state_.scene.width;
            s.height = state_.scene.height;
            state_.scene = s;
            state_.animation.onPath = false;
            state_.split.on = true;
            state_.split.right = s.shading;
            // Through the object's middle: both halves show it.
            state_.split.divider = dividerThroughObjects(state_.scene);
            camera_.reset(state_.scene.camera);
            camera_.setMode(state_.cameraMode);
            return;
        }
    }

    // " --inspect X,Y" while a point is inspected, so the copied command draws its arrows.
    std::string inspectFlag() const {
        if (!stats_.inspect) return {};
        return " --inspect " + std::to_string(stats_.inspect->x) + "," +
               std::to_string(stats_.inspect->y);
    }

    std::optional<std::string> saveScene() {
        try {
            const auto path = stampedPath(".json");
            saveSceneFile(path, state_.scene);
            state_.lastSceneFile = path.string();
            state_.lastError.clear();
            std::cout << "phonglab: scene " << path.string() << std::endl;
            return path.string();
        } catch (const std::exception& e) {
            state_.lastError = e.what();
            std::cerr << "phonglab lab: " << e.what() << std::endl;
            return std::nullopt;
        }
    }

    // For the end-to-end tests: every widget's name and rectangle, and the state they wait on.
    void writeLayout() {
        const Camera& c = state_.scene.camera;
        const ImVec2 mouse = ImGui::GetIO().MousePos;
        layout_.setState("frame", std::to_string(framesDrawn_));
        layout_.setState(
            "view", std::to_string(state_.scene.width) + " " + std::to_string(state_.scene.height));
        // Where the panel sees the pointer ("none" while the window has no focus).
        layout_.setState("mouse", ImGui::IsMousePosValid(&mouse)
                                      ? std::to_string(static_cast<int>(mouse.x)) + " " +
                                            std::to_string(static_cast<int>(mouse.y))
                                      : std::string("none"));
        std::string camera;
        for (const glm::vec3& v : {c.position, c.target}) {
            for (int i = 0; i < 3; ++i) camera.append(shortestText(v[i])).append(" ");
        }
        layout_.setState("camera", camera);
        layout_.setState("shading", describe(state_.scene.shading));
        // The table's entry material 0 is exactly, or "none".
        const auto entry = tableMaterialOf(state_.scene.materials.at(0));
        layout_.setState("material0",
                         entry ? std::string(kMaterialTableNames[*entry]) : std::string("none"));
        // Material 0's maps' sources, diffuse|specular|emission ("none" for each it lacks).
        std::string maps;
        for (const std::string& m : state_.scene.materials.at(0).maps) {
            maps += (maps.empty() ? "" : "|") + (m.empty() ? std::string("none") : m);
        }
        layout_.setState("maps0", maps);
        layout_.setState("refused", refused_.empty() ? std::string("none") : refused_);
        // What the panel says of a map and of a mesh that could not be had, each apart.
        layout_.setState("map_error",
                         state_.mapError.empty() ? std::string("none") : state_.mapError);
        layout_.setState("mesh_error",
                         state_.meshError.empty() ? std::string("none") : state_.meshError);
        // How each was read: "read", "last-good" (its file cannot be read now; its last good
        // read is drawn), or "none".
        std::string reads;
        for (const std::string& m : state_.scene.materials.at(0).maps) {
            reads +=
                (reads.empty() ? "" : "|") + std::string(m.empty()                   ? "none"
                                                         : mapReadProblem(m).empty() ? "read"
                                                                                     : "last-good");
        }
        layout_.setState("maps0_read", reads);
        layout_.setState("panel_redraws", std::to_string(panelCache_.redraws()));
        layout_.setState("view_alone_frames", std::to_string(viewAloneFrames_));
        // The split's divider: its column in the view, or "off".
        layout_.setState("divider", state_.split.on ? std::to_string(dividerX()) : "off");
        // Live shaders: how many reloads, and the errors shown, their lines joined by '|'
        // ("none").
        layout_.setState("shader_reloads", std::to_string(stats_.shaderReloads));
        std::string error = stats_.shaderError;
        for (char& ch : error) ch = ch == '\n' ? '|' : ch;
        layout_.setState("shader_error", error.empty() ? "none" : error);
        // What the inspect section shows: the pixel, light 0's N.L, the unclamped colour.
        if (stats_.inspect && !stats_.inspect->cpu.lights.empty()) {
            const PixelLedger& l = stats_.inspect->cpu;
            const glm::vec3& u = l.colorUnclamped;
            layout_.setState("inspect", std::to_string(stats_.inspect->x) + " " +
                                            std::to_string(stats_.inspect->y) + " " +
                                            shortestText(l.lights[0].nDotL) + " " +
                                            shortestText(u.x) + " " + shortestText(u.y) + " " +
                                            shortestText(u.z));
        } else {
            layout_.setState("inspect", "none");
        }
        // The Exercise section: "none", "running", "passed" or "failed"; the checks finished;
        // the diagnosis ("none"); the learner's colour at the inspected pixel ("none").
        const ExerciseStatus& x = stats_.exercise;
        layout_.setState("exercise_verdict", x.running  ? "running"
                                             : !x.done  ? "none"
                                             : x.passed ? "passed"
                                                        : "failed");
        layout_.setState("exercise_checks", std::to_string(x.checks));
        layout_.setState("note", state_.lastNote.empty() ? "none" : state_.lastNote);
        layout_.setState("exercise_diagnosis", x.diagnosis.empty() ? "none" : x.diagnosis);
        layout_.setState("exercise_line", x.line.empty() ? "none" : x.line);
        // The line table: "ROWS FIRST" (FIRST the first wrong line, 0 when none), or "none".
        if (stats_.lines && stats_.lines->unavailable.empty()) {
            int first = 0;
            for (const VariableRow& v : stats_.lines->variables) first = v.first ? v.line : first;
            layout_.setState("inspect_lines", std::to_string(stats_.lines->variables.size()) + " " +
                                                  std::to_string(first));
        } else {
            layout_.setState("inspect_lines", "none");
        }
        if (stats_.inspect && stats_.inspect->yours) {
            const Rgba8 p = *stats_.inspect->yours;
            layout_.setState("inspect_yours", std::to_string(p.r) + " " + std::to_string(p.g) +
                                                  " " + std::to_string(p.b));
        } else {
            layout_.setState("inspect_yours", "none");
        }
        try {
            layout_.writeIfChanged(layoutFile_);
        } catch (const std::exception& e) {
            std::cerr << "phonglab lab: " << e.what() << std::endl;
            layoutFile_.clear();
        }
    }

    // Mesa's software rasterizer does not wait for the display on swap, whatever the swap
    // interval says, so with vsync on the loop would spin both cores at hundreds of fps. There
    // the lab keeps to 60 frames a second itself.
    void limitFrameRate(Clock::time_point frameStart) {
        if (options_.frames > 0 || !window_.vsync() || !softwareRenderer_) return;
        const auto until = frameStart + std::chrono::microseconds(16667);
        if (watcher_) {
            // A save ends the wait: the next frame starts at once and rebuilds.
            const auto left =
                std::chrono::duration_cast<std::chrono::microseconds>(until - Clock::now());
            if (left.count() > 0) watcher_->waitForChange(left);
            return;
        }
        std::this_thread::sleep_until(until);
    }

    // The panel's frame times are the means over half a second, shown twice a second: figures
    // that changed every frame would make the panel's picture change every frame, and the panel
    // cache draw it every frame (and no one reads a number that changes 60 times a second).
    void recordFrame(double dt) {
        shownSeconds_ += dt;
        ++shownFrames_;
        if (shownSeconds_ < 0.5 && stats_.fps > 0.0) return;
        stats_.cpuFrameMs = shownSeconds_ * 1000.0 / shownFrames_;
        stats_.fps = shownSeconds_ > 0.0 ? shownFrames_ / shownSeconds_ : 0.0;
        stats_.gpuFrameMs = gpuTimer_.lastMs();
        stats_.panelRedraws = panelCache_.redraws();
        shownSeconds_ = 0.0;
        shownFrames_ = 0;
    }

    LabOptions options_;
    MeshLibrary meshes_;  // every mesh the scene names, read before the window opens
    int startMeshes_ = 0;
    LabWindow window_;
    ImGuiSession imgui_;
    SceneRenderer renderer_;
    std::optional<FileWatcher> watcher_;     // live shaders only
    std::optional<LearnerProgram> learner_;  // the scene's program, its last good build
    std::optional<LearnerTrace> trace_;      // its traced programs (render/learner_trace.h)
    int learnerBuilds_ = 0;
    // The line table, and the point and build it was made for.
    std::optional<LineTable> lineTable_;
    std::optional<InspectedPoint> tablePoint_;
    int tableBuild_ = -1;
    std::string learnerError_;  // why the last build of it failed
    ExerciseRunner exercise_;
    bool checkWanted_ = false;  // a check to start when none runs
    std::string drawError_;     // a variant that could not be built at all
    MeshCheck meshCheck_;
    MapCheck mapCheck_;
    std::shared_ptr<const Mesh> object0Mesh_;
    NormalMatrixErrorFigure normalMatrixFigure_;  // the panel's normal matrix figures
    Scene splitScene_;                            // the split's right half (drawSplit)
    std::string refused_;  // why render would refuse the scene as drawn, this frame
    gl::GpuTimer gpuTimer_;
    CameraController camera_;
    LabState state_;
    LabStats stats_;
    int framesRun_ = 0;
    long framesDrawn_ = 0;
    PanelCache panelCache_;      // the panel drawn again only when it changes
    double shownSeconds_ = 0.0;  // since the stats were last shown
    int shownFrames_ = 0;
    ViewPointer pointer_;  // the left button on the view: click, camera or divider
    ImageBlitter blitter_;
    bool softwareRenderer_ = false;
    bool presentPart_ = false;  // the view alone shown while the panel stands
    long viewAloneFrames_ = 0;  // frames that showed the view alone
    WidgetLayout layout_;
    std::string layoutFile_;  // PHONGLAB_LAYOUT_FILE, empty when not asked for
};

}  // namespace

int runLab(const LabOptions& options) {
    Lab lab(options);
    return lab.run();
}

}  // namespace phonglab
