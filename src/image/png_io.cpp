// PNG through Debian's stb library (the implementation lives in libstb.so).
#include "image/png_io.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <stb_image.h>
#include <stb_image_write.h>

#include "image/atomic_file.h"
#include "util/regular_file.h"

namespace phonglab {

std::vector<std::uint8_t> encodePng(const Image& img) {
    std::vector<std::uint8_t> encoded;
    auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(context);
        const auto* bytes = static_cast<const std::uint8_t*>(data);
        out->insert(out->end(), bytes, bytes + size);
    };
    if (stbi_write_png_to_func(append, &encoded, img.width(), img.height(), 4, img.bytes(),
                               img.width() * 4) == 0) {
        throw std::runtime_error("cannot encode a PNG image");
    }
    return encoded;
}

void writePng(const std::filesystem::path& path, const Image& img) {
    writeFileAtomically(path, encodePng(img));
}

std::optional<Image> decodeRgba8(const std::string& bytes, std::string& why) {
    int w = 0, h = 0, channels = 0;
    unsigned char* pixels =
        stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                              static_cast<int>(bytes.size()), &w, &h, &channels, 4);
    if (pixels == nullptr) {
        // stb gives no reason for some damage (a file cut off before its end).
        const char* reason = stbi_failure_reason();
        why = reason != nullptr && reason[0] != '\0'
                  ? std::string(reason)
                  : std::string("damaged or cut off before its end");
        return std::nullopt;
    }
    Image img(w, h);
    std::memcpy(img.bytes(), pixels, static_cast<std::size_t>(w) * h * 4);
    stbi_image_free(pixels);
    return img;
}

Image readPng(const std::filesystem::path& path) {
    std::string why;
    auto img = decodeRgba8(readRegularFile(path, kMaxPngFileBytes, "a PNG file"), why);
    if (!img) throw std::runtime_error("cannot decode PNG " + path.string() + ": " + why);
    return std::move(*img);
}

}  // namespace phonglab
