// Reading a lighting map (the Lighting maps chapter's diffuse, specular or emission map) from a
// PNG or JPEG file, every way a file can be wrong named with the file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "image/image.h"

namespace phonglab {

// The largest map file read, and the largest side: 16384, GL 3.3's usual texture limit and the
// renderer's own image limit. A header that says more is refused before anything is allocated.
inline constexpr std::size_t kMaxTextureFileBytes = 256u << 20;
inline constexpr int kMaxTextureSide = 16384;

// A map as RGBA8, rows top first (as the file stores them; the renderer flips nothing: v = 0 is
// the image's first row, as stb_image and the chapter's code without a flip give it). Grey, grey
// and alpha, RGB and RGBA files are read; 16-bit PNGs are converted to 8 bits (the maps are 8-bit
// in GL). The values are taken as they are, linear, as the chapter's GL_RGB textures take them.
// Throws InputFileError naming the file: not there or not a regular file, empty, neither PNG
// nor JPEG, a side of 0 or over kMaxTextureSide (from the header, before decoding), damaged or
// cut off.
Image readTextureFile(const std::filesystem::path& path);

// The same from bytes already read; `name` is the file's name in the messages.
Image decodeTexture(const std::string& bytes, const std::string& name);

}  // namespace phonglab
