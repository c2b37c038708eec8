// GpuTimer: GPU time of a span of GL commands, from GL_TIME_ELAPSED queries read a few frames
// late so that asking never stalls the pipeline.
#pragma once

#include <array>

#include "gl/gl_object.h"

namespace phonglab::gl {

class GpuTimer {
  public:
    GpuTimer();
    void begin();
    void end();
    // The latest finished measurement in milliseconds, or a negative number if none yet.
    double lastMs() const { return lastMs_; }

  private:
    static constexpr int kRing = 4;
    std::array<QueryName, kRing> queries_;
    std::array<bool, kRing> pending_{};
    int next_ = 0;
    double lastMs_ = -1.0;
};

}  // namespace phonglab::gl
