// GL error checks and context facts.
#include "gl/gl_error.h"

#include "gl/gl_api.h"

namespace phonglab::gl {

namespace {
std::string glString(GLenum which) {
    const auto* s = reinterpret_cast<const char*>(glGetString(which));
    return s != nullptr ? s : "(unknown)";
}
}  // namespace

void checkGlError(const char* what) {
    GLenum first = glGetError();
    if (first == GL_NO_ERROR) return;
    while (glGetError() != GL_NO_ERROR) {
    }
    if (first == GL_OUT_OF_MEMORY) throw GlError("out of memory while " + std::string(what));
    throw GlError(std::string(what) + " failed with GL error 0x" + [](GLenum e) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%04X", e);
        return std::string(buf);
    }(first));
}

std::string rendererString() {
    return glString(GL_RENDERER);
}
std::string versionString() {
    return glString(GL_VERSION);
}

void requireGl33() {
#ifndef __EMSCRIPTEN__                       // a WebGL2 context is OpenGL ES 3.0, which is enough
    const int version = epoxy_gl_version();  // e.g. 45 for 4.5, 30 for ES 3.0
    const bool es = !epoxy_is_desktop_gl();
    if (version < (es ? 30 : 33)) {
        throw GlError(std::string(es ? "OpenGL ES 3.0" : "OpenGL 3.3") +
                      " or newer is needed, the driver gives " + versionString() + " (" +
                      rendererString() + ")");
    }
#endif
}

}  // namespace phonglab::gl
