// Text through stb_easy_font: its quads are axis-aligned rectangles, filled here.
#include "image/text.h"

#include <algorithm>
#include <cmath>
#include <vector>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace phonglab {

namespace {
struct QuadVertex {
    float x, y, z;
    unsigned char color[4];
};
}  // namespace

void drawText(Image& img, int x, int y, const std::string& text, Rgba8 color, int scale) {
    std::string copy = text;                               // stb_easy_font takes a char*
    std::vector<QuadVertex> quads(copy.size() * 60 + 16);  // at most ~60 quads a glyph
    const int n = stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, quads.data(),
                                      static_cast<int>(quads.size() * sizeof(QuadVertex)));
    for (int q = 0; q < n; ++q) {
        const QuadVertex* v = &quads[static_cast<std::size_t>(q) * 4];
        const float x0 = std::min({v[0].x, v[1].x, v[2].x, v[3].x});
        const float x1 = std::max({v[0].x, v[1].x, v[2].x, v[3].x});
        const float y0 = std::min({v[0].y, v[1].y, v[2].y, v[3].y});
        const float y1 = std::max({v[0].y, v[1].y, v[2].y, v[3].y});
        const auto s = static_cast<float>(scale);
        const int px0 = static_cast<int>(std::lround(x0 * s)),
                  px1 = static_cast<int>(std::lround(x1 * s));
        const int py0 = static_cast<int>(std::lround(y0 * s)),
                  py1 = static_cast<int>(std::lround(y1 * s));
        for (int py = py0; py < py1; ++py) {
            for (int px = px0; px < px1; ++px) {
                const int ix = x + px, iy = y + py;
                if (ix >= 0 && iy >= 0 && ix < img.width() && iy < img.height()) {
                    img.at(ix, iy) = color;
                }
            }
        }
    }
}

int textWidth(const std::string& text, int scale) {
    std::string copy = text;
    return stb_easy_font_width(copy.data()) * scale;
}

int textHeight(const std::string& text, int scale) {
    std::string copy = text;
    return stb_easy_font_height(copy.data()) * scale;
}

}  // namespace phonglab
