// PNG encoding and decoding of Image (8-bit RGBA, rows top first).
#pragma once

#include <filesystem>

#include "image/image.h"

namespace phonglab {

// Writes img as an RGBA PNG through a temporary file and a rename. Throws std::runtime_error.
void writePng(const std::filesystem::path& path, const Image& img);

// Reads any 8-bit PNG as RGBA. Throws std::runtime_error naming the file.
Image readPng(const std::filesystem::path& path);

}  // namespace phonglab
