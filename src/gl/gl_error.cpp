// GL error checks and context facts.
#include "gl/gl_error.h"

#include <epoxy/gl.h>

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
    const int version = epoxy_gl_version();  // e.g. 45 for 4.5
    if (version < 33) {
        throw GlError("OpenGL 3.3 or newer is needed, the driver gives " + versionString() + " (" +
                      rendererString() + ")");
    }
}

}  // namespace phonglab::gl
