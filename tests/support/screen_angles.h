// Arrows' directions on a screen, compared: the side view's tests (the lab's and the page's).
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

namespace phonglab::test {

// The direction from (x0, y0) to (x1, y1) on the screen, in degrees.
inline double screenDegrees(double x0, double y0, double x1, double y1) {
    return std::atan2(y1 - y0, x1 - x0) * 180.0 / 3.14159265358979;
}

// Every two of the named directions (degrees) lie more than `least` degrees apart.
inline void expectPointApart(const std::map<std::string, double>& degrees, double least) {
    for (const auto& [a, da] : degrees) {
        for (const auto& [b, db] : degrees) {
            if (a >= b) continue;
            double d = std::abs(da - db);
            d = std::min(d, 360.0 - d);
            EXPECT_GT(d, least) << a << " and " << b << " point " << d << " degrees apart";
        }
    }
}

}  // namespace phonglab::test
