// Ring of timer queries.
#include "gl/gpu_timer.h"

namespace phonglab::gl {

GpuTimer::GpuTimer() {
    for (QueryName& q : queries_) q = makeQuery();
}

void GpuTimer::begin() {
    // Collect whatever finished, oldest first, before reusing the slot.
    for (int i = 0; i < kRing; ++i) {
        const int slot = (next_ + i) % kRing;
        if (!pending_[slot]) continue;
        GLint available = 0;
        glGetQueryObjectiv(queries_[slot].id(), GL_QUERY_RESULT_AVAILABLE, &available);
        if (available == 0 && slot != next_) continue;
        GLuint64 ns = 0;
        glGetQueryObjectui64v(queries_[slot].id(), GL_QUERY_RESULT,
                              &ns);  // waits only if slot==next_
        lastMs_ = static_cast<double>(ns) / 1.0e6;
        pending_[slot] = false;
    }
    glBeginQuery(GL_TIME_ELAPSED, queries_[next_].id());
}

void GpuTimer::end() {
    glEndQuery(GL_TIME_ELAPSED);
    pending_[next_] = true;
    next_ = (next_ + 1) % kRing;
}

}  // namespace phonglab::gl
