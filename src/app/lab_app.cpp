// The lab's window, main loop and the actions its panel and keys request.
#include "app/lab_app.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <thread>
#include <vector>

// GLFW must not include GL headers of its own: libepoxy provides GL.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <epoxy/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/camera_controller.h"
#include "app/key_bindings.h"
#include "app/lab_panel.h"
#include "app/lab_state.h"
#include "cli/scene_flags.h"
#include "gl/gl_error.h"
#include "gl/gpu_timer.h"
#include "image/png_io.h"
#include "platform/lab_window.h"
#include "render/render_image.h"
#include "render/scene_renderer.h"
#include "util/frame_stats.h"

namespace phonglab {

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

std::filesystem::path screenshotPath() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    std::filesystem::path p = std::string("phonglab-") + stamp + ".png";
    for (int n = 2; std::filesystem::exists(p); ++n) {
        p = std::string("phonglab-") + stamp + "-" + std::to_string(n) + ".png";
    }
    return std::filesystem::absolute(p);
}

CameraInput cameraInput(const LabWindow& w, const InputEvents& e, bool keyboardFree, bool mouseFree,
                        CameraMode mode) {
    CameraInput in;
    if (keyboardFree) {
        auto axis = [&](int plus, int minus) {
            return (w.keyDown(plus) ? 1.0f : 0.0f) - (w.keyDown(minus) ? 1.0f : 0.0f);
        };
        in.move = {axis(GLFW_KEY_D, GLFW_KEY_A), axis(GLFW_KEY_SPACE, GLFW_KEY_LEFT_CONTROL),
                   axis(GLFW_KEY_W, GLFW_KEY_S)};
        in.fast = w.keyDown(GLFW_KEY_LEFT_SHIFT) || w.keyDown(GLFW_KEY_RIGHT_SHIFT);
    }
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

class Lab {
  public:
    explicit Lab(const LabOptions& o)
        : options_(o),
          window_(WindowConfig{o.scene.width, o.scene.height, "phonglab — basic lighting", o.msaa,
                               o.frames > 0 ? false : o.vsync}),
          imgui_(window_),
          camera_(o.scene.camera) {
        state_.scene = o.scene;
        state_.view.showPanel = !o.hidePanel;
        state_.view.msaa = o.msaa;
        state_.view.vsync = window_.vsync();
        state_.animation.onPath = o.animate || o.scene.time.has_value();
        state_.animation.playing = o.animate;
        state_.animation.time = o.scene.time.value_or(0.0);
        renderer_.compileAll();  // shader errors now, not at the first switch of model
        stats_.renderer = gl::rendererString();
        stats_.version = gl::versionString();
        softwareRenderer_ = stats_.renderer.find("llvmpipe") != std::string::npos ||
                            stats_.renderer.find("softpipe") != std::string::npos;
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
            // The scene's size is the view's: the copied command reproduces what is on screen.
            state_.scene.width = fbWidth;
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
            if (!io.WantCaptureKeyboard) {
                for (int key : events.keysPressed) applyKeyPress(key, state_, requests);
            }
            // Keys fly the camera only while the pointer is over the 3D view and no panel field
            // has the keyboard: Ctrl+click on a slider, or typing, never moves the view.
            updateCamera(events, dt, !io.WantCaptureKeyboard && !io.WantCaptureMouse,
                         !io.WantCaptureMouse);
            updateAnimation(dt);
            if (state_.view.showPanel) {
                drawPanel(state_, stats_, requests, PanelContext{window_.hasMsaa()});
            }
            drawHelpOverlay(state_);
            applyViewSettings();

            // --- draw --------------------------------------------------------------------
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            gpuTimer_.begin();
            renderer_.draw(state_.scene);
            gpuTimer_.end();
            if (requests.screenshot) saveScreenshot(state_.scene);
            ImGui::Render();
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            window_.swapBuffers();
            limitFrameRate(now);

            // --- bookkeeping -------------------------------------------------------------
            recordFrame(dt);
            handleRequests(requests);
            if (options_.frames > 0) {
                if (framesRun_ > 0) frameMs.push_back(dt * 1000.0);  // swap to swap
                if (++framesRun_ > options_.frames) break;
            }
        }
        if (options_.frames > 0) {
            const FrameStats s = summarize(frameMs);
            std::printf("frames %d median %.3f ms p95 %.3f ms\n", options_.frames, s.medianMs,
                        s.p95Ms);
        }
        return 0;
    }

  private:
    void updateCamera(const InputEvents& e, double dt, bool keyboardFree, bool mouseFree) {
        camera_.setMode(state_.cameraMode);
        // The panel may have changed the fov; the wheel changes it from there.
        camera_.setFov(state_.scene.camera.fovDegrees);
        if (camera_.update(cameraInput(window_, e, keyboardFree, mouseFree, state_.cameraMode),
                           dt)) {
            state_.scene.camera = camera_.camera();
        }
    }

    void updateAnimation(double dt) {
        LightAnimationState& a = state_.animation;
        // The path repeats every 4 pi seconds (sin T: 2 pi, sin T/2: 4 pi); wrapping keeps the
        // clock small, so a copied --time stays exact however long the lab has run.
        constexpr double kPeriod = 4.0 * 3.14159265358979323846;  // the time slider's range
        if (a.playing) a.time = std::fmod(a.time + dt * a.speed, kPeriod);
        if (a.onPath) {
            state_.scene.time = a.time;
        } else {
            state_.scene.time.reset();
        }
    }

    void applyViewSettings() {
        renderer_.options().wireframe = state_.wireframe;
        if (window_.hasMsaa()) {
            if (state_.view.msaa) {
                glEnable(GL_MULTISAMPLE);
            } else {
                glDisable(GL_MULTISAMPLE);
            }
        }
        if (options_.frames == 0 && state_.view.vsync != window_.vsync()) {
            window_.setVsync(state_.view.vsync);
        }
    }

    // Draws the frame again into an offscreen framebuffer, exactly as `phonglab render` does
    // (no MSAA, no panel), rather than reading the window, whose hidden pixels are undefined.
    void saveScreenshot(const Scene& frame) {
        try {
            const bool wireframe = renderer_.options().wireframe;
            renderer_.options().wireframe = false;
            const Image img = renderImage(renderer_, frame);
            renderer_.options().wireframe = wireframe;
            const auto path = screenshotPath();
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
        if (r.copyCommand) {
            state_.lastCommand = renderCommandFor(state_.scene, "phonglab.png");
            window_.setClipboard(state_.lastCommand);
            std::cout << "phonglab: copied " << state_.lastCommand << std::endl;
        }
        if (r.reset) {
            resetToChapterDefaults(state_);
            camera_.reset(state_.scene.camera);
            camera_.setMode(state_.cameraMode);
        }
        if (r.quit) window_.requestClose();
    }

    // Mesa's software rasterizer does not wait for the display on swap, whatever the swap
    // interval says, so with vsync on the loop would spin both cores at hundreds of fps. There
    // the lab keeps to 60 frames a second itself.
    void limitFrameRate(Clock::time_point frameStart) {
        if (options_.frames > 0 || !window_.vsync() || !softwareRenderer_) return;
        std::this_thread::sleep_until(frameStart + std::chrono::microseconds(16667));
    }

    void recordFrame(double dt) {
        stats_.cpuFrameMs = dt * 1000.0;
        stats_.fps = dt > 0.0 ? 1.0 / dt : 0.0;
        stats_.gpuFrameMs = gpuTimer_.lastMs();
    }

    LabOptions options_;
    LabWindow window_;
    ImGuiSession imgui_;
    SceneRenderer renderer_;
    gl::GpuTimer gpuTimer_;
    CameraController camera_;
    LabState state_;
    LabStats stats_;
    int framesRun_ = 0;
    bool softwareRenderer_ = false;
};

}  // namespace

int runLab(const LabOptions& options) {
    Lab lab(options);
    return lab.run();
}

}  // namespace phonglab
