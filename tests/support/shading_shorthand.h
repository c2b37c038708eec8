// The `--shading` shorthands as an enum, for test tables that step through them.
#pragma once

#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace phonglab {

enum class ShadingModel { Phong, Gouraud, Blinn, Flat };  // kShadingShorthands' order

// gtest prints a parameter with this; without it, a byte dump.
inline void PrintTo(ShadingModel m, std::ostream* os) {
    *os << kShadingShorthands[static_cast<std::size_t>(m)].name;
}

namespace test {

inline void useShading(Scene& s, ShadingModel m) {
    applyShorthand(s.shading, kShadingShorthands[static_cast<std::size_t>(m)]);
}
inline void useShading(Scene& s, std::string_view name) {
    for (const ShadingShorthand& h : kShadingShorthands) {
        if (h.name == name) return applyShorthand(s.shading, h);
    }
    throw std::invalid_argument("no shorthand " + std::string(name));
}

}  // namespace test
}  // namespace phonglab
