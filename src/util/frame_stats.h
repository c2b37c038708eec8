// FrameStats: median and 95th percentile of a series of frame times.
#pragma once

#include <vector>

namespace phonglab {

struct FrameStats {
    double medianMs = 0.0;
    double p95Ms = 0.0;
    double fps() const { return medianMs > 0.0 ? 1000.0 / medianMs : 0.0; }
};

// Nearest-rank percentiles of the samples (milliseconds); zeros for an empty series.
FrameStats summarize(std::vector<double> samplesMs);

}  // namespace phonglab
