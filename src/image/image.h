// An 8-bit RGBA image with its rows stored top first, as image viewers show them.
#pragma once

#include <cstdint>
#include <vector>

namespace phonglab {

struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

class Image {
  public:
    Image() = default;
    Image(int width, int height, Rgba8 fill = {});

    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return width_ == 0 || height_ == 0; }

    Rgba8& at(int x, int y) { return pixels_[index(x, y)]; }
    const Rgba8& at(int x, int y) const { return pixels_[index(x, y)]; }

    std::uint8_t* bytes() { return reinterpret_cast<std::uint8_t*>(pixels_.data()); }
    const std::uint8_t* bytes() const {
        return reinterpret_cast<const std::uint8_t*>(pixels_.data());
    }

    friend bool operator==(const Image& a, const Image& b) {
        return a.width_ == b.width_ && a.height_ == b.height_ && a.pixels_ == b.pixels_;
    }

    // GL reads rows bottom first; this turns such an image top first (and back).
    void flipRows();

  private:
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
    int width_ = 0;
    int height_ = 0;
    std::vector<Rgba8> pixels_;
};
static_assert(sizeof(Rgba8) == 4);

}  // namespace phonglab
