// A pixel on the command line (`--pixel X,Y`, `--inspect X,Y`): X right, Y down from the image's
// top-left pixel, inside the scene's image.
#pragma once

#include <string>
#include <utility>

#include "scene/scene.h"

namespace phonglab {

// Throws UsageError naming the flag, the value and the scene's accepted range.
std::pair<int, int> parsePixelOption(const std::string& flag, const std::string& text,
                                     const Scene& scene);

}  // namespace phonglab
