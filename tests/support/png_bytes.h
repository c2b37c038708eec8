// PNG files as bytes for the map tests: an image's, a header alone that claims a size, and a
// large one-bit grey image written in no time.
#pragma once

#include <cstdint>
#include <string>

#include "image/image.h"

namespace phonglab::test {

// The PNG file of `img`, as phonglab writes one.
std::string pngBytesOf(const Image& img);
// A PNG signature and IHDR (8-bit RGBA) that claim w x h, with no image data after them.
std::string claimedPngHeader(std::uint32_t w, std::uint32_t h);
// A PNG of side x side one-bit grey pixels, all white but the first row's first pixel black,
// its deflate stream in stored blocks.
std::string storedGreyPng(std::uint32_t side);

}  // namespace phonglab::test
