// PNG bytes for the map tests.
#include "support/png_bytes.h"

#include <algorithm>
#include <vector>

#include "image/png_io.h"

namespace phonglab::test {

std::string pngBytesOf(const Image& img) {
    const std::vector<std::uint8_t> png = encodePng(img);
    return std::string(png.begin(), png.end());
}

std::string claimedPngHeader(std::uint32_t w, std::uint32_t h) {
    std::string s = "\x89PNG\r\n\x1a\n";
    auto be32 = [&](std::uint32_t v) {
        for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xffu);
    };
    be32(13);
    s += "IHDR";
    be32(w);
    be32(h);
    s += std::string("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA
    be32(0);                                      // the CRC (stb does not check it)
    return s;
}

std::string storedGreyPng(std::uint32_t side) {
    auto be32 = [](std::string& s, std::uint32_t v) {
        for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xffu);
    };
    std::uint32_t table[256];
    for (std::uint32_t n = 0; n < 256; ++n) {
        std::uint32_t c = n;
        for (int k = 0; k < 8; ++k) c = c & 1u ? 0xedb88320u ^ (c >> 1) : c >> 1;
        table[n] = c;
    }
    auto chunk = [&](std::string& out, const char* type, const std::string& data) {
        be32(out, static_cast<std::uint32_t>(data.size()));
        const std::string body = type + data;
        std::uint32_t crc = 0xffffffffu;
        for (const char ch : body)
            crc = table[(crc ^ static_cast<unsigned char>(ch)) & 0xffu] ^ (crc >> 8);
        out += body;
        be32(out, crc ^ 0xffffffffu);
    };
    std::string ihdr;
    be32(ihdr, side);
    be32(ihdr, side);
    ihdr += std::string("\x01\x00\x00\x00\x00", 5);  // 1 bit, grey
    const std::size_t row = 1 + (side + 7) / 8;      // the filter byte, then the bits
    std::string raw(row * side, static_cast<char>(0xff));
    for (std::size_t y = 0; y < side; ++y) raw[y * row] = 0;  // filter: none
    raw[1] = static_cast<char>(0x7f);                         // the first pixel black
    std::string z = "\x78\x01";
    std::uint32_t a = 1, b = 0;
    for (const char ch : raw) {
        a = (a + static_cast<unsigned char>(ch)) % 65521u;
        b = (b + a) % 65521u;
    }
    for (std::size_t at = 0; at < raw.size(); at += 65535) {
        const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
        z += static_cast<char>(at + n == raw.size() ? 1 : 0);
        z += static_cast<char>(n & 0xff);
        z += static_cast<char>(n >> 8);
        z += static_cast<char>(~n & 0xff);
        z += static_cast<char>((~n >> 8) & 0xff);
        z.append(raw, at, n);
    }
    be32(z, (b << 16) | a);
    std::string png = "\x89PNG\r\n\x1a\n";
    chunk(png, "IHDR", ihdr);
    chunk(png, "IDAT", z);
    chunk(png, "IEND", "");
    return png;
}

}  // namespace phonglab::test
