// How a lighting map is filtered (--filter), GL's names for it.
#pragma once

#include <array>
#include <string_view>

namespace phonglab {

// --filter: nearest (GL_NEAREST), linear (GL_LINEAR, level 0 only) or mipmap (min filter
// GL_LINEAR_MIPMAP_LINEAR, mag GL_LINEAR: trilinear, the default).
enum class TextureFilter { Nearest = 0, Linear = 1, Mipmap = 2 };
inline constexpr std::array<std::string_view, 3> kTextureFilterNames = {"nearest", "linear",
                                                                        "mipmap"};

}  // namespace phonglab
