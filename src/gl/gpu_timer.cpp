// Ring of timer queries.
#include "gl/gpu_timer.h"

#ifdef __EMSCRIPTEN__
// WebGL2's timer queries: EXT_disjoint_timer_query_webgl2 (enabled by the page's lab).
#include <GLES2/gl2ext.h>
#endif

namespace phonglab::gl {

namespace {
#ifdef __EMSCRIPTEN__
constexpr GLenum kTimeElapsed = GL_TIME_ELAPSED_EXT;
bool available(GLuint q) {
    GLuint a = 0;
    glGetQueryObjectuiv(q, GL_QUERY_RESULT_AVAILABLE, &a);
    return a != 0;
}
GLuint64 nanoseconds(GLuint q) {
    GLuint ns = 0;  // WebGL2 reads a query's result as 32 bits (up to 4 s)
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &ns);
    return ns;
}
#else
constexpr GLenum kTimeElapsed = GL_TIME_ELAPSED;
bool available(GLuint q) {
    GLint a = 0;
    glGetQueryObjectiv(q, GL_QUERY_RESULT_AVAILABLE, &a);
    return a != 0;
}
GLuint64 nanoseconds(GLuint q) {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(q, GL_QUERY_RESULT, &ns);  // waits until it is there
    return ns;
}
#endif
}  // namespace

GpuTimer::GpuTimer() {
    for (QueryName& q : queries_) q = makeQuery();
}

void GpuTimer::begin() {
    // Collect whatever finished, oldest first, before reusing the slot.
    for (int i = 0; i < kRing; ++i) {
        const int slot = (next_ + i) % kRing;
        if (!pending_[slot]) continue;
        // Waits only for the slot about to be reused (a browser never waits: it says 0 until
        // the result is there).
        if (!available(queries_[slot].id()) && slot != next_) continue;
        lastMs_ = static_cast<double>(nanoseconds(queries_[slot].id())) / 1.0e6;
        pending_[slot] = false;
    }
    glBeginQuery(kTimeElapsed, queries_[next_].id());
}

void GpuTimer::end() {
    glEndQuery(kTimeElapsed);
    pending_[next_] = true;
    next_ = (next_ + 1) % kRing;
}

}  // namespace phonglab::gl
