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

Image readPng(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + path.string());
    const std::vector<unsigned char> data{std::istreambuf_iterator<char>(in), {}};
    int w = 0, h = 0, channels = 0;
    unsigned char* pixels =
        stbi_load_from_memory(data.data(), static_cast<int>(data.size()), &w, &h, &channels, 4);
    if (pixels == nullptr) {
        throw std::runtime_error("cannot decode PNG " + path.string() + ": " +
                                 stbi_failure_reason());
    }
    Image img(w, h);
    std::memcpy(img.bytes(), pixels, static_cast<std::size_t>(w) * h * 4);
    stbi_image_free(pixels);
    return img;
}

}  // namespace phonglab
