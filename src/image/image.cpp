// Image storage and row flipping.
#include "image/image.h"

#include <algorithm>

namespace phonglab {

Image::Image(int width, int height, Rgba8 fill)
    : width_(width),
      height_(height),
      pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill) {}

void Image::flipRows() {
    for (int y = 0; y < height_ / 2; ++y) {
        auto top = pixels_.begin() + static_cast<std::ptrdiff_t>(index(0, y));
        auto bottom = pixels_.begin() + static_cast<std::ptrdiff_t>(index(0, height_ - 1 - y));
        std::swap_ranges(top, top + width_, bottom);
    }
}

}  // namespace phonglab
