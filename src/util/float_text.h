// Floating-point text both ways, locale-independent: std::to_chars/from_chars where the standard
// library has them for floats (GCC's), a strtod/printf equivalent where it has not (the web
// build's libc++, which has them for integers only).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace phonglab {

// The whole of `text` as a double, as std::from_chars reads it (no leading '+' or space, no
// hexadecimal); nullopt when it is not one number.
std::optional<double> doubleFromText(std::string_view text);

// The shortest text that reads back as exactly `v`.
std::string shortestFloatText(float v);
std::string shortestDoubleText(double v);

}  // namespace phonglab
