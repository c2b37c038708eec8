// Text in an Image: stb_easy_font's segment glyphs (about 6 x 12 pixels a character at scale 1),
// for the labels of plots written as PNG.
#pragma once

#include <string>

#include "image/image.h"

namespace phonglab {

// Draws `text` with its top-left at (x, y), each glyph pixel `scale` pixels wide.
void drawText(Image& img, int x, int y, const std::string& text, Rgba8 color, int scale = 1);

// The size drawText would cover.
int textWidth(const std::string& text, int scale = 1);
int textHeight(const std::string& text, int scale = 1);

}  // namespace phonglab
