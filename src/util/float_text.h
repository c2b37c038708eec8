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

// The shortest text that reads back as exactly `v`: the fewest significant digits, written plain
// or with an exponent, whichever is shorter (plain on a tie), as std::to_chars writes it: 100, not
// 1e+02; 1e+06, not 1000000.
std::string shortestFloatText(float v);
std::string shortestDoubleText(double v);

// The same made with snprintf and strtod, what the web build uses (its libc++ has no to_chars
// for floats); declared for the test that holds it to std::to_chars.
std::string shortestFloatTextPrinted(float v);
std::string shortestDoubleTextPrinted(double v);

}  // namespace phonglab
