// The current context's features, read from its version string and extensions.
#include "gl/gl_features.h"

#include <string_view>

#include <cstring>
#include <string>

#include "gl/gl_api.h"

namespace phonglab::gl {

namespace {
bool hasExtension(const char* name) {
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
        if (e != nullptr && std::strcmp(e, name) == 0) return true;
    }
    return false;
}
}  // namespace

GlFeatures queryFeatures() {
    GlFeatures f;
#ifdef __EMSCRIPTEN__
    f.es = true;
    // Emscripten lists WebGL extensions with a GL_ prefix.
    f.timerQueries = hasExtension("GL_EXT_disjoint_timer_query_webgl2") ||
                     hasExtension("EXT_disjoint_timer_query_webgl2");
#else
    f.es = !epoxy_is_desktop_gl();
    f.polygonMode = !f.es;
    f.timerQueries = !f.es || hasExtension("GL_EXT_disjoint_timer_query");
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    f.llvmpipe = renderer != nullptr &&
                 std::string_view(renderer).find("llvmpipe") != std::string_view::npos;
#endif
    return f;
}

void setPolygonLines([[maybe_unused]] bool lines, [[maybe_unused]] bool offset) {
#ifndef __EMSCRIPTEN__
    glPolygonMode(GL_FRONT_AND_BACK, lines ? GL_LINE : GL_FILL);
    if (offset) {
        glEnable(GL_POLYGON_OFFSET_LINE);
    } else {
        glDisable(GL_POLYGON_OFFSET_LINE);
    }
#endif
}

}  // namespace phonglab::gl
