// Median and p95 by nearest rank.
#include <gtest/gtest.h>

#include "util/frame_stats.h"

namespace phonglab {
namespace {

TEST(FrameStats, MedianAndP95) {
    std::vector<double> v;
    for (int i = 100; i >= 1; --i) v.push_back(i);  // unsorted on purpose
    const FrameStats s = summarize(v);
    EXPECT_DOUBLE_EQ(s.medianMs, 50.5);
    EXPECT_DOUBLE_EQ(s.p95Ms, 95.0);
    EXPECT_NEAR(s.fps(), 1000.0 / 50.5, 1e-9);
    EXPECT_DOUBLE_EQ(summarize({3.0}).p95Ms, 3.0);
    EXPECT_DOUBLE_EQ(summarize({}).medianMs, 0.0);
}

}  // namespace
}  // namespace phonglab
