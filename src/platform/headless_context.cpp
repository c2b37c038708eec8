// EGL display selection and context creation without any window system.
#include "platform/headless_context.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <epoxy/egl.h>

#include "gl/gl_error.h"
#include "util/sanitizers.h"
#include "util/signal_cleanup.h"

namespace phonglab {

struct HeadlessContext::Egl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
};

namespace {

bool hasExtension(const char* list, const char* name) {
    if (list == nullptr) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    }
    return false;
}

std::string eglErrorName() {
    const EGLint e = eglGetError();
    switch (e) {
        case EGL_NOT_INITIALIZED:
            return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS:
            return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC:
            return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE:
            return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG:
            return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT:
            return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY:
            return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH:
            return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER:
            return "EGL_BAD_PARAMETER";
        default:
            break;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "EGL error 0x%04X", static_cast<unsigned>(e));
    return buf;
}

// Initialises the display and makes a 3.3 core (or ES 3.0) context current on it, or explains
// why not.
bool tryDisplay(EGLDisplay display, EGLDisplay& outDisplay, EGLContext& outContext,
                std::string& why, const std::string& label, GlApi api) {
    const bool es = api == GlApi::Es3;
    if (display == EGL_NO_DISPLAY) {
        why += label + ": no display; ";
        return false;
    }
    EGLint major = 0, minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
        why += label + ": eglInitialize failed (" + eglErrorName() + "); ";
        return false;
    }
    if (eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API) != EGL_TRUE) {
        why += label + (es ? ": no OpenGL ES API; " : ": no desktop OpenGL API; ");
        eglTerminate(display);
        return false;
    }
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, es ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT,
                                    EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    const char* displayExtensions = eglQueryString(display, EGL_EXTENSIONS);
    const bool noConfig = hasExtension(displayExtensions, "EGL_KHR_no_config_context");
    if (!noConfig &&
        (eglChooseConfig(display, configAttribs, &config, 1, &count) != EGL_TRUE || count == 0)) {
        why += label + ": no OpenGL config; ";
        eglTerminate(display);
        return false;
    }
    const EGLint desktopAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     3,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_NONE};
    // WebGL2's API: what the web page's renderer gets, here without a browser.
    const EGLint esAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0,
                                EGL_NONE};
    const EGLint* contextAttribs = es ? esAttribs : desktopAttribs;
    EGLContext context = eglCreateContext(display, noConfig ? EGL_NO_CONFIG_KHR : config,
                                          EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT) {
        why += label + (es ? ": no OpenGL ES 3.0 context (" : ": no OpenGL 3.3 core context (") +
               eglErrorName() + "); ";
        eglTerminate(display);
        return false;
    }
    // Surfaceless: the renderer draws into its own framebuffer object.
    if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
        why += label + ": cannot make the context current without a surface (" + eglErrorName() +
               "); ";
        eglDestroyContext(display, context);
        eglTerminate(display);
        return false;
    }
    outDisplay = display;
    outContext = context;
    return true;
}

// Hardware devices from EGL_EXT_device_enumeration; Mesa's software device is left for the
// surfaceless platform, which picks the same driver with less ceremony.
std::vector<EGLDeviceEXT> hardwareDevices(const char* clientExtensions) {
    std::vector<EGLDeviceEXT> devices;
    if (!hasExtension(clientExtensions, "EGL_EXT_device_enumeration") &&
        !hasExtension(clientExtensions, "EGL_EXT_device_base")) {
        return devices;
    }
    EGLint count = 0;
    if (eglQueryDevicesEXT(0, nullptr, &count) != EGL_TRUE || count <= 0) return devices;
    std::vector<EGLDeviceEXT> all(static_cast<std::size_t>(count));
    eglQueryDevicesEXT(count, all.data(), &count);
    for (EGLint i = 0; i < count; ++i) {
        const char* ext = eglQueryDeviceStringEXT(all[i], EGL_EXTENSIONS);
        if (!hasExtension(ext, "EGL_MESA_device_software")) devices.push_back(all[i]);
    }
    return devices;
}

}  // namespace

namespace {
// Under the sanitizers, Mesa's software driver is kept loaded until exit. Mesa unloads it when
// EGL terminates; LeakSanitizer then finds the driver's own leaks with no symbols, and the
// suppressions (tests/lsan.supp: the driver's leaks, nothing of phonglab's) cannot match them.
void keepDriverLoaded() {
#if defined(PHONGLAB_ASAN)
    static const bool pinned = [] {
        std::vector<std::string> dirs;
        if (const char* env = std::getenv("LIBGL_DRIVERS_PATH")) dirs.emplace_back(env);
        for (const char* d : {"/usr/lib/x86_64-linux-gnu/dri", "/usr/lib/aarch64-linux-gnu/dri",
                              "/usr/lib64/dri", "/usr/lib/dri"}) {
            dirs.emplace_back(d);
        }
        for (const std::string& dir : dirs) {
            const std::string path = dir + "/swrast_dri.so";
            if (dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE) != nullptr)
                return true;
        }
        return false;
    }();
    (void)pinned;
#endif
}
}  // namespace

HeadlessContext::HeadlessContext(GlApi api) : egl_(std::make_unique<Egl>()) {
    const CrashActivity activity("opening a GL context through EGL", true);
    keepDriverLoaded();
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    std::string why;
    bool ok = false;
    if (hasExtension(client, "EGL_EXT_platform_device")) {
        for (EGLDeviceEXT device : hardwareDevices(client)) {
            EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
            if ((ok = tryDisplay(d, egl_->display, egl_->context, why, "EGL device", api))) {
                platform_ = "EGL device";
                break;
            }
        }
    }
    if (!ok && hasExtension(client, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d =
            eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if ((ok = tryDisplay(d, egl_->display, egl_->context, why, "EGL surfaceless", api)))
            platform_ = "EGL surfaceless";
    }
    if (!ok) {
        if ((ok = tryDisplay(eglGetDisplay(EGL_DEFAULT_DISPLAY), egl_->display, egl_->context, why,
                             "EGL default display", api))) {
            platform_ = "EGL default display";
        }
    }
    if (!ok) {
        if (why.size() >= 2) why.resize(why.size() - 2);
        throw std::runtime_error("no headless OpenGL context: " +
                                 (why.empty() ? std::string("no EGL platform found") : why));
    }
    gl::requireGl33();
}

HeadlessContext::~HeadlessContext() {
    if (egl_->display != EGL_NO_DISPLAY) {
        eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (egl_->context != EGL_NO_CONTEXT) eglDestroyContext(egl_->display, egl_->context);
        eglTerminate(egl_->display);
    }
}

void HeadlessContext::makeCurrent() {
    eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context);
}

}  // namespace phonglab
