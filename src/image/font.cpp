// Font through stb_truetype (compiled into Debian's libstb): glyph bitmaps blended by coverage.
#include "image/font.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <stb_truetype.h>

namespace phonglab {

struct Font::Face {
    std::vector<unsigned char> data;
    stbtt_fontinfo info{};
};

namespace {
// The next code point of UTF-8 text; a malformed byte stands for itself (Latin-1), so that a
// label never stops drawing half way.
int nextCodePoint(std::string_view text, std::size_t& i) {
    const auto b = static_cast<unsigned char>(text[i++]);
    int extra = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : 0;
    if (extra == 0 || i + static_cast<std::size_t>(extra) > text.size()) return b;
    int cp = b & (0x3F >> extra);
    for (int k = 0; k < extra; ++k) {
        const auto c = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
        if ((c & 0xC0) != 0x80) return b;
        cp = (cp << 6) | (c & 0x3F);
    }
    i += static_cast<std::size_t>(extra);
    return cp;
}
}  // namespace

Font::Font(const std::filesystem::path& file) : face_(std::make_unique<Face>()) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read the font " + file.string());
    face_->data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const int offset = stbtt_GetFontOffsetForIndex(face_->data.data(), 0);
    if (face_->data.size() < 12 || offset < 0 ||
        stbtt_InitFont(&face_->info, face_->data.data(), offset) == 0) {
        throw std::runtime_error(file.string() + ": not a TrueType font");
    }
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

const Font& Font::sans() {
    static const Font font(PHONGLAB_FONT_FILE);
    return font;
}

namespace {
// Walks `text`'s glyphs: calls glyph(codePoint, pen) with each glyph's pen position (kerning
// applied), and returns the pen after the last one. width and draw lay text out the same way.
template <typename Glyph>
float layOut(const stbtt_fontinfo& info, std::string_view text, float scale, float pen,
             Glyph glyph) {
    int previous = 0;
    for (std::size_t i = 0; i < text.size();) {
        const int cp = nextCodePoint(text, i);
        if (previous != 0) {
            pen += scale * static_cast<float>(stbtt_GetCodepointKernAdvance(&info, previous, cp));
        }
        glyph(cp, pen);
        int advance = 0, bearing = 0;
        stbtt_GetCodepointHMetrics(&info, cp, &advance, &bearing);
        pen += scale * static_cast<float>(advance);
        previous = cp;
    }
    return pen;
}
}  // namespace

int Font::width(std::string_view text, float pixels) const {
    const float scale = stbtt_ScaleForPixelHeight(&face_->info, pixels);
    return static_cast<int>(std::ceil(layOut(face_->info, text, scale, 0.0f, [](int, float) {})));
}

int Font::lineHeight(float pixels) const {
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&face_->info, &ascent, &descent, &gap);
    const float scale = stbtt_ScaleForPixelHeight(&face_->info, pixels);
    return static_cast<int>(std::ceil(scale * static_cast<float>(ascent - descent)));
}

void Font::draw(Image& img, int x, int y, std::string_view text, Rgba8 color, float pixels) const {
    const float scale = stbtt_ScaleForPixelHeight(&face_->info, pixels);
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&face_->info, &ascent, &descent, &gap);
    const int baseline = y + static_cast<int>(std::lround(scale * static_cast<float>(ascent)));
    std::vector<unsigned char> bitmap;
    layOut(face_->info, text, scale, static_cast<float>(x), [&](int cp, float pen) {
        // The glyph is rasterised at its sub-pixel position, so spacing stays even.
        const float shift = pen - std::floor(pen);
        int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
        stbtt_GetCodepointBitmapBoxSubpixel(&face_->info, cp, scale, scale, shift, 0.0f, &x0, &y0,
                                            &x1, &y1);
        const int w = x1 - x0, h = y1 - y0;
        if (w <= 0 || h <= 0) return;
        bitmap.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
        stbtt_MakeCodepointBitmapSubpixel(&face_->info, bitmap.data(), w, h, w, scale, scale, shift,
                                          0.0f, cp);
        const int left = static_cast<int>(std::floor(pen)) + x0;
        for (int gy = 0; gy < h; ++gy) {
            for (int gx = 0; gx < w; ++gx) {
                const int px = left + gx, py = baseline + y0 + gy;
                if (px < 0 || py < 0 || px >= img.width() || py >= img.height()) continue;
                const int cover = bitmap[static_cast<std::size_t>(gy * w + gx)];
                if (cover == 0) continue;
                Rgba8& d = img.at(px, py);
                auto mix = [cover](std::uint8_t under, std::uint8_t over) {
                    return static_cast<std::uint8_t>((under * (255 - cover) + over * cover + 127) /
                                                     255);
                };
                d = {mix(d.r, color.r), mix(d.g, color.g), mix(d.b, color.b), d.a};
            }
        }
    });
}

}  // namespace phonglab
