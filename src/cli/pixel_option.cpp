// Checking a pixel against the scene's size.
#include "cli/pixel_option.h"

#include <cmath>

#include "scene/usage_error.h"
#include "scene/value_parsing.h"

namespace phonglab {

std::pair<int, int> parsePixelOption(const std::string& flag, const std::string& text,
                                     const Scene& scene) {
    const auto xy = parseFiniteList(text, 2);
    auto inside = [](double v, int size) { return v == std::floor(v) && v >= 0 && v < size; };
    if (!xy || !inside((*xy)[0], scene.width) || !inside((*xy)[1], scene.height)) {
        throw UsageError(flag, text,
                         "X,Y: whole numbers, X in 0.." + std::to_string(scene.width - 1) +
                             " and Y in 0.." + std::to_string(scene.height - 1) +
                             " (from the top-left pixel)");
    }
    return {static_cast<int>((*xy)[0]), static_cast<int>((*xy)[1])};
}

}  // namespace phonglab
