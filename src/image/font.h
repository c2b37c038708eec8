// Font: a TrueType face (DejaVu Sans from Debian's fonts-dejavu-core) drawn antialiased into an
// Image, for labels people read: contact sheets, film captions.
#pragma once

#include <filesystem>
#include <memory>
#include <string_view>

#include "image/image.h"

namespace phonglab {

class Font {
  public:
    // Reads a .ttf file; throws std::runtime_error naming the file when it cannot be read or is
    // not a font.
    explicit Font(const std::filesystem::path& file);
    ~Font();
    Font(Font&&) noexcept;
    Font& operator=(Font&&) noexcept;

    // The sans-serif face found when phonglab was built, read once.
    static const Font& sans();

    // The advance width of `text` (UTF-8) in pixels at a line height of `pixels`.
    int width(std::string_view text, float pixels) const;
    // From the top of a line to the bottom of its descenders.
    int lineHeight(float pixels) const;
    // Draws `text` with its line's top-left at (x, y), blending `color` by coverage; what falls
    // outside the image is skipped.
    void draw(Image& img, int x, int y, std::string_view text, Rgba8 color, float pixels) const;

  private:
    struct Face;
    std::unique_ptr<Face> face_;
};

}  // namespace phonglab
