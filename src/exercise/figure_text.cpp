// The check's figures as text.
#include "exercise/figure_text.h"

#include <cmath>
#include <cstdio>

namespace phonglab {

std::string figureText(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", static_cast<double>(v));
    return buf;
}

std::string rgbText(const glm::vec3& c) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%d, %d, %d)", static_cast<int>(std::lround(c.x * 255.0f)),
                  static_cast<int>(std::lround(c.y * 255.0f)),
                  static_cast<int>(std::lround(c.z * 255.0f)));
    return buf;
}

std::string listText(const std::string* names, std::size_t count) {
    std::string s;
    for (std::size_t i = 0; i < count; ++i) {
        s += (i == 0 ? "" : i + 1 == count ? " and " : ", ") + names[i];
    }
    return s;
}

}  // namespace phonglab
