// UTF-8 text and bytes that are not: file names are bytes, JSON holds only UTF-8.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace phonglab {

// Whether `s` is well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool isUtf8(std::string_view s);

// `s` with each byte that is not part of well-formed UTF-8 written as \xNN, for messages.
std::string escapeNonUtf8(std::string_view s);

// A value as a message quotes it: bytes that are not UTF-8 and control characters (a NUL had
// cut a message short) written as \xNN, and past `limit` bytes cut, saying how long it was (a
// 100 KB value had been echoed whole).
std::string valueForMessage(std::string_view s, std::size_t limit = 200);

}  // namespace phonglab
