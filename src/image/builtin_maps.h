// The project's own lighting maps, made here from a few lines of arithmetic (no image copied
// from anywhere): a wooden crate with a steel frame, the Lighting maps chapter's subject, with
// its specular map (the steel bright, the wood dark) and an emission pattern, so that the
// chapter's scene runs with nothing to download.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "image/image.h"

namespace phonglab {

struct BuiltinMap {
    std::string_view name;     // after "builtin:"
    std::string_view meaning;  // for --help and messages
};
inline constexpr std::array<BuiltinMap, 6> kBuiltinMaps = {{
    {"crate", "a wooden crate with a steel frame, 512x512 (a diffuse map)"},
    {"crate-specular", "the crate's specular map: the steel bright, the wood almost black"},
    {"crate-emission", "glowing green lines over the crate's planks (an emission map)"},
    {"crate-specular-inverted", "the specular map inverted: the wood shines, the steel not"},
    {"crate-specular-colour", "a specular map in colour: copper steel, blue bevels, green wood"},
    {"crate-specular-colour-red", "the coloured specular map's red channel in all three"},
}};
inline constexpr std::string_view kBuiltinPrefix = "builtin:";

// The map called `name` (without the prefix), made on each call; nullopt for no such name.
std::optional<Image> builtinMap(std::string_view name);
// The built-in map whose every mip level `name`'s levels invert (crate-specular-inverted's are
// crate-specular's inverted, as a shader's 1.0 - texture(...) inverts the filtered texel), or
// empty: its levels are its own.
std::string_view builtinInversionOf(std::string_view name);

}  // namespace phonglab
