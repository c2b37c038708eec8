// LabWindow: a GLFW window with an OpenGL 3.3 core context (depth 24, no stencil) and its input.
#pragma once

#include <string>
#include <vector>

#include "platform/gl_context.h"

struct GLFWwindow;

namespace phonglab {

struct WindowConfig {
    int width = 800;
    int height = 600;
    std::string title = "phonglab";
    bool msaa = false;  // a 4-sample default framebuffer, so MSAA can be switched on live
    bool vsync = true;
};

// What happened since the last poll. Keys are GLFW key codes.
struct InputEvents {
    std::vector<int> keysPressed;  // key-down events, in order (repeats excluded)
    std::vector<int> keyMods;      // each one's GLFW modifier bits (GLFW_MOD_CONTROL, ...)
    double scrollY = 0.0;
    double cursorDx = 0.0, cursorDy = 0.0;  // pixels the cursor moved
    // The left button's presses and releases in order, each where the cursor was (framebuffer
    // pixels from the top-left).
    struct LeftButton {
        bool down = false;
        double x = 0.0, y = 0.0;
    };
    std::vector<LeftButton> leftButton;
    double cursorX = 0.0, cursorY = 0.0;  // where the cursor is now, framebuffer pixels
};

class LabWindow final : public GlContext {
  public:
    // Throws std::runtime_error when there is no display or the context cannot be made.
    explicit LabWindow(const WindowConfig& config);
    ~LabWindow() override;
    LabWindow(const LabWindow&) = delete;
    LabWindow& operator=(const LabWindow&) = delete;

    void makeCurrent() override;
    std::string platformName() const override { return "GLFW window"; }

    GLFWwindow* handle() const { return window_; }
    bool shouldClose() const;
    void requestClose();
    // Polls (or, when minimised, waits for) events and returns what arrived since the last call.
    InputEvents poll();
    void waitEvents();
    void swapBuffers();
    // Whether presentPart works in this window: an X window whose GLX has
    // GLX_MESA_copy_sub_buffer (Mesa's software and most of its hardware drivers).
    bool canPresentPart() const { return copySubBuffer_; }
    // Shows the back buffer's rectangle (framebuffer pixels from the bottom-left) in the window
    // and leaves the rest of the window as it was last shown. No wait for vsync: meant for a
    // software renderer, whose swap never waits either.
    void presentPart(int x, int y, int width, int height);
    // Whether the window's content was lost since the last call (exposed after being covered):
    // what presentPart left standing has to be shown again.
    bool takeExposed();
    void setVsync(bool on);
    bool vsync() const { return vsync_; }
    bool hasMsaa() const { return msaa_; }
    bool keyDown(int glfwKey) const;
    bool mouseButtonDown(int glfwButton) const;
    // Framebuffer size in pixels (differs from the window size on HiDPI screens); 0x0 minimised.
    void framebufferSize(int& width, int& height) const;
    void setClipboard(const std::string& text);

  private:
    static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void onScroll(GLFWwindow* w, double dx, double dy);
    static void onCursor(GLFWwindow* w, double x, double y);
    static void onMouseButton(GLFWwindow* w, int button, int action, int mods);
    static void onRefresh(GLFWwindow* w);

    GLFWwindow* window_ = nullptr;
    bool vsync_ = true;
    bool msaa_ = false;
    InputEvents pending_;
    double lastX_ = 0.0, lastY_ = 0.0;
    bool haveCursor_ = false;
    bool copySubBuffer_ = false;
    bool exposed_ = true;  // nothing shown yet
};

}  // namespace phonglab
