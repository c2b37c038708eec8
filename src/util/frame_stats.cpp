// Percentiles by nearest rank.
#include "util/frame_stats.h"

#include <algorithm>
#include <cmath>

namespace phonglab {

namespace {
double percentile(const std::vector<double>& sorted, double p) {
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(sorted.size())));
    return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}
}  // namespace

FrameStats summarize(std::vector<double> samplesMs) {
    if (samplesMs.empty()) return {};
    std::sort(samplesMs.begin(), samplesMs.end());
    const std::size_t n = samplesMs.size();
    const double median =
        n % 2 == 1 ? samplesMs[n / 2] : 0.5 * (samplesMs[n / 2 - 1] + samplesMs[n / 2]);
    return {median, percentile(samplesMs, 0.95)};
}

}  // namespace phonglab
