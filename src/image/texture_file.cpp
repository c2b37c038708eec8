// Lighting maps through Debian's stb_image: the header checked first, then decoded.
#include "image/texture_file.h"

#include <cstring>

#include <stb_image.h>

#include "image/png_io.h"
#include "util/regular_file.h"

namespace phonglab {

namespace {

bool startsWith(const std::string& bytes, const char* magic, std::size_t n) {
    return bytes.size() >= n && std::memcmp(bytes.data(), magic, n) == 0;
}

// A PNG's IHDR width and height (big-endian, right after the signature, the chunk's length and
// its type), read here so that a size too large is named as a size: stb_image's header scan
// refuses it too, as "damaged".
bool pngSize(const std::string& bytes, long long& w, long long& h) {
    if (bytes.size() < 24 || bytes.compare(12, 4, "IHDR") != 0) return false;
    auto be32 = [&](std::size_t at) {
        long long v = 0;
        for (std::size_t k = 0; k < 4; ++k) v = v * 256 + static_cast<unsigned char>(bytes[at + k]);
        return v;
    };
    w = be32(16);
    h = be32(20);
    return true;
}

void checkSize(long long w, long long h, const std::string& name) {
    if (w < 1 || h < 1 || w > kMaxTextureSide || h > kMaxTextureSide) {
        throw InputFileError(name, "is " + std::to_string(w) + "x" + std::to_string(h) +
                                       "; a map's sides are 1 to " +
                                       std::to_string(kMaxTextureSide) + " pixels");
    }
}

}  // namespace

Image decodeTexture(const std::string& bytes, const std::string& name) {
    if (bytes.empty()) throw InputFileError(name, "empty: expected a PNG or JPEG image");
    const bool png = startsWith(bytes, "\x89PNG\r\n\x1a\n", 8);
    const bool jpeg = startsWith(bytes, "\xff\xd8\xff", 3);
    if (!png && !jpeg) {
        throw InputFileError(name, "not a PNG or JPEG image (its first bytes are neither's)");
    }
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const int size = static_cast<int>(bytes.size());
    // The header's size first: a file that claims 100000 x 100000 is refused here, before a
    // decoder allocates for it.
    long long pw = 0, ph = 0;
    if (png && pngSize(bytes, pw, ph)) checkSize(pw, ph, name);
    int w = 0, h = 0, channels = 0;
    if (stbi_info_from_memory(data, size, &w, &h, &channels) == 0) {
        const char* why = stbi_failure_reason();
        throw InputFileError(
            name, std::string("cannot read its ") + (png ? "PNG" : "JPEG") + " header: " +
                      (why != nullptr && why[0] != '\0' ? std::string(why)
                                                        : std::string("damaged or cut off")));
    }
    checkSize(w, h, name);
    std::string why;
    auto img = decodeRgba8(bytes, why);
    if (!img) {
        throw InputFileError(
            name, std::string("cannot decode the ") + (png ? "PNG" : "JPEG") + " image: " + why);
    }
    return std::move(*img);
}

Image readTextureFile(const std::filesystem::path& path) {
    return decodeTexture(readRegularFile(path, kMaxTextureFileBytes, "a map"), path.string());
}

}  // namespace phonglab
