// GLFW window creation and input collection; one set of callbacks, owned by the window.
#include "platform/lab_window.h"

#include <cstdlib>
#include <stdexcept>
#include <tuple>

// GLFW must not include GL headers of its own: libepoxy provides GL.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <epoxy/gl.h>

#include "gl/gl_error.h"

// Last: Xlib's macros (None, Bool, Status) would clash with the headers above.
#include <epoxy/glx.h>

namespace phonglab {

namespace {
std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description != nullptr ? description : "unknown GLFW error";
}
}  // namespace

LabWindow::LabWindow(const WindowConfig& config) : vsync_(config.vsync), msaa_(config.msaa) {
    if (glfwInit() != GLFW_TRUE) {
        throw std::runtime_error("cannot open a window (" + lastGlfwError() +
                                 "); without a display, use `phonglab render -o FILE.png`");
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);  // llvmpipe clears slowly with an uncleared stencil
    glfwWindowHint(GLFW_SAMPLES, config.msaa ? 4 : 0);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    window_ = glfwCreateWindow(config.width, config.height, config.title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) {
        const std::string why = lastGlfwError();
        glfwTerminate();
        throw std::runtime_error("cannot open an OpenGL 3.3 core window (" + why +
                                 "); without one, use `phonglab render -o FILE.png`");
    }
    glfwSetWindowUserPointer(window_, this);
    // Installed before Dear ImGui's backend, which chains to these.
    glfwSetKeyCallback(window_, &LabWindow::onKey);
    glfwSetScrollCallback(window_, &LabWindow::onScroll);
    glfwSetCursorPosCallback(window_, &LabWindow::onCursor);
    glfwSetMouseButtonCallback(window_, &LabWindow::onMouseButton);
    glfwSetWindowRefreshCallback(window_, &LabWindow::onRefresh);
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(vsync_ ? 1 : 0);
    try {
        gl::requireGl33();
    } catch (...) {
        glfwDestroyWindow(window_);
        glfwTerminate();
        throw;
    }
    // GLFW's X11 windows have GLX contexts (asked only there: GLX's library is loaded then).
    if (std::getenv("DISPLAY") != nullptr &&
        glfwGetWindowAttrib(window_, GLFW_CONTEXT_CREATION_API) == GLFW_NATIVE_CONTEXT_API &&
        glXGetCurrentContext() != nullptr) {
        Display* display = glXGetCurrentDisplay();
        copySubBuffer_ =
            display != nullptr &&
            epoxy_has_glx_extension(display, DefaultScreen(display), "GLX_MESA_copy_sub_buffer");
    }
}

LabWindow::~LabWindow() {
    if (window_ != nullptr) glfwDestroyWindow(window_);
    glfwTerminate();
}

void LabWindow::makeCurrent() {
    glfwMakeContextCurrent(window_);
}
bool LabWindow::shouldClose() const {
    return glfwWindowShouldClose(window_) == GLFW_TRUE;
}
void LabWindow::requestClose() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

// Window coordinates to framebuffer pixels (they differ on HiDPI screens).
static std::pair<double, double> toPixels(GLFWwindow* w, double x, double y) {
    int ww = 0, wh = 0, fw = 0, fh = 0;
    glfwGetWindowSize(w, &ww, &wh);
    glfwGetFramebufferSize(w, &fw, &fh);
    if (ww > 0 && wh > 0) {
        x *= static_cast<double>(fw) / ww;
        y *= static_cast<double>(fh) / wh;
    }
    return {x, y};
}

InputEvents LabWindow::poll() {
    glfwPollEvents();
    InputEvents out = std::move(pending_);
    pending_ = {};
    std::tie(out.cursorX, out.cursorY) = toPixels(window_, lastX_, lastY_);
    return out;
}

void LabWindow::waitEvents() {
    glfwWaitEventsTimeout(0.1);
}
void LabWindow::swapBuffers() {
    glfwSwapBuffers(window_);
}

void LabWindow::presentPart(int x, int y, int width, int height) {
    if (!copySubBuffer_) throw std::logic_error("presentPart without GLX_MESA_copy_sub_buffer");
    glXCopySubBufferMESA(glXGetCurrentDisplay(), glXGetCurrentDrawable(), x, y, width, height);
}

bool LabWindow::takeExposed() {
    const bool was = exposed_;
    exposed_ = false;
    return was;
}

void LabWindow::onRefresh(GLFWwindow* w) {
    static_cast<LabWindow*>(glfwGetWindowUserPointer(w))->exposed_ = true;
}

void LabWindow::setVsync(bool on) {
    vsync_ = on;
    glfwSwapInterval(on ? 1 : 0);
}

bool LabWindow::keyDown(int key) const {
    return glfwGetKey(window_, key) == GLFW_PRESS;
}
bool LabWindow::mouseButtonDown(int button) const {
    return glfwGetMouseButton(window_, button) == GLFW_PRESS;
}

void LabWindow::framebufferSize(int& width, int& height) const {
    glfwGetFramebufferSize(window_, &width, &height);
}

void LabWindow::setClipboard(const std::string& text) {
    glfwSetClipboardString(window_, text.c_str());
}

void LabWindow::onKey(GLFWwindow* w, int key, int, int action, int mods) {
    auto* self = static_cast<LabWindow*>(glfwGetWindowUserPointer(w));
    if (action == GLFW_PRESS) {
        self->pending_.keysPressed.push_back(key);
        self->pending_.keyMods.push_back(mods);
    }
}

void LabWindow::onScroll(GLFWwindow* w, double, double dy) {
    static_cast<LabWindow*>(glfwGetWindowUserPointer(w))->pending_.scrollY += dy;
}

void LabWindow::onCursor(GLFWwindow* w, double x, double y) {
    auto* self = static_cast<LabWindow*>(glfwGetWindowUserPointer(w));
    if (self->haveCursor_) {
        self->pending_.cursorDx += x - self->lastX_;
        self->pending_.cursorDy += y - self->lastY_;
    }
    self->lastX_ = x;
    self->lastY_ = y;
    self->haveCursor_ = true;
}

void LabWindow::onMouseButton(GLFWwindow* w, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT || (action != GLFW_PRESS && action != GLFW_RELEASE))
        return;
    auto* self = static_cast<LabWindow*>(glfwGetWindowUserPointer(w));
    // Where the last motion event before this one left the cursor: glfwGetCursorPos asks the X
    // server where the pointer is now, past moves still queued after the press (a fast drag's
    // press then missed the divider it was on).
    const auto [x, y] = toPixels(w, self->lastX_, self->lastY_);
    self->pending_.leftButton.push_back({action == GLFW_PRESS, x, y});
}

}  // namespace phonglab
