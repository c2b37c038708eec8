// The web build's float text (snprintf and strtod) is the desktop's (std::to_chars): the panel
// and the page print a number the same way (the page had printed the far plane as 1e+02).
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "util/float_text.h"

namespace phonglab {
namespace {

TEST(FloatText, PrintedIsToCharsForEveryKindOfNumber) {
    std::vector<float> values = {0.0f,   -0.0f, 1.0f,     100.0f,   60.0f,     1e6f,        1e-4f,
                                 0.001f, 1.2f,  -2.5f,    32.0f,    12.566f,   1234567.0f,  1e-7f,
                                 3e38f,  0.1f,  1.0f / 3, 16384.0f, 0.015625f, 123456789.0f};
    for (int i = -30; i <= 30; ++i) values.push_back(std::ldexp(1.2345f, i));
    for (const float v : values) {
        EXPECT_EQ(shortestFloatTextPrinted(v), shortestFloatText(v)) << v;
        EXPECT_EQ(shortestDoubleTextPrinted(v), shortestDoubleText(v)) << v;
    }
    EXPECT_EQ(shortestFloatTextPrinted(100.0f), "100");
    EXPECT_EQ(shortestFloatTextPrinted(1e6f), "1e+06");
}

}  // namespace
}  // namespace phonglab
