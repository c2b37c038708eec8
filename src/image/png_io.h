// PNG encoding and decoding of Image (8-bit RGBA, rows top first).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"

namespace phonglab {

// img as the bytes of an RGBA PNG file. Throws std::runtime_error.
std::vector<std::uint8_t> encodePng(const Image& img);

// Writes img as an RGBA PNG through a temporary file and a rename. Throws std::runtime_error.
void writePng(const std::filesystem::path& path, const Image& img);

// The largest PNG file read: 256 MiB, far past a 16384x16384 image's few MiB of a rendered scene.
inline constexpr std::size_t kMaxPngFileBytes = 256u << 20;

// Decodes an image stb_image reads (PNG, JPEG) to RGBA8, rows top first; nullopt with `why` set
// (stb's reason, or that it is damaged or cut off) when it cannot.
std::optional<Image> decodeRgba8(const std::string& bytes, std::string& why);

// Reads any 8-bit PNG as RGBA, from a regular file of up to kMaxPngFileBytes (a FIFO or a device
// is refused, not read). Throws std::runtime_error naming the file.
Image readPng(const std::filesystem::path& path);

}  // namespace phonglab
